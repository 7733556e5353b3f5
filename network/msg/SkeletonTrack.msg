# One track (OpenPTrack's SkeletonTrack, plus the filters' state).
uint64 id
float64 created_s
float64 last_seen_s
int32 detections
bool validated
float64 age_s
float64 confidence  # the mean over present joints
uint8 visibility  # 0 VISIBLE (seen at this stamp), 1 OCCLUDED (not seen at it)
float64 x  # the centroid on the ground plane, world
float64 y
float64 vx
float64 vy
std_msgs/ColorRGBA color  # the track's colour in the markers
JointTrack[15] joints
Baseline[] baselines
