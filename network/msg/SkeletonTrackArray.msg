# The fusion node's tracks at one instant.
std_msgs/Header header  # stamp: the instant the tracks are for; frame_id: world
float64 stamp_s
int32 camera_index  # the detection this output follows; -1: a timed output
uint64 frame_index
float64 capture_wall_s  # that detection's capture_wall_s
SkeletonTrack[] tracks
