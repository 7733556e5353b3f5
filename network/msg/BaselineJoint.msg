bool present
geometry_msgs/Point position
int32 samples
