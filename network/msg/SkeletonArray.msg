# One camera's detector output for one colour image (OpenPTrack's SkeletonArrayMsg).
std_msgs/Header header  # stamp: the colour capture; frame_id: the colour optical frame
float64 stamp_s  # the colour capture time, exactly (seconds)
string camera_name
int32 camera_index
uint64 frame_index
float64 capture_wall_s  # wall clock (s since the epoch) the capture was published; 0: unknown
Skeleton[] skeletons
