# One capture's exact truth as its camera saw it, with the colour view's label images: what the
# simulated 2D detector reads.
std_msgs/Header header
float64 stamp_s
int32 camera_index
uint64 frame_index
PersonView[] people
sensor_msgs/Image instance_colour  # 16UC1: person id + 1, 0 = none
sensor_msgs/Image part_colour  # mono8: the body part
