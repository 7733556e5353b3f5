# What one capture of a simulated or replayed Kinect was: published with its images.
std_msgs/Header header  # stamp: the colour capture, as in the colour image's header
string camera_name
int32 camera_index
uint64 frame_index
float64 stamp_s  # depth capture time, exactly
float64 colour_stamp_s  # colour capture time, exactly
uint64 capture_sequence  # the capture's place in the network's capture order
float64 published_wall_s  # wall clock (s since the epoch) of publishing
