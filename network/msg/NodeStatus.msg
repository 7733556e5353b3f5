# A node's state, counters and readiness, published at each change and once a second.
std_msgs/Header header
string node
string role  # sim, camera, fusion, monitor, record
string camera
uint8 state  # 0 starting, 1 ready, 2 running, 3 done, 4 failed
string rig  # the camera names this node was started with, comma-separated
uint64 received
uint64 processed
uint64 published
uint64 dropped
uint64 rejected
int32 last_camera_index  # the last input handled (lockstep acknowledgement)
uint64 last_frame_index
float64 cpu_s  # process CPU
float64 rss_mb  # resident memory
float64 lag_s  # how far behind (sim: scene time)
string detail  # the fusion's statistics as JSON, an error message...
