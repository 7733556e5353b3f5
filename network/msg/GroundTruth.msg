# The exact people at one capture's colour instant: for scoring only.
std_msgs/Header header
float64 stamp_s
string camera_name
int32 camera_index
uint64 frame_index
uint64 capture_sequence
PersonPose[] people
