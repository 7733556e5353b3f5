# One joint of a track.
bool present  # false: nothing else is meaningful
geometry_msgs/Point position  # world, metres
geometry_msgs/Vector3 velocity  # m/s
float64[9] covariance  # of the position, row-major, m^2
float64 confidence
float64 last_seen_s
