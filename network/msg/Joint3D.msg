# One joint of a camera's skeleton: the fields of OpenPTrack's Joint3DMsg, plus the 2D keypoint
# and the measurement covariance.
float64 x  # the lifted point in the colour camera frame, metres
float64 y
float64 z
float32 confidence  # the 2D detector's, in [0, 1]
bool valid  # passed the lifting rules
float64 u_px  # the 2D keypoint in the (distorted) colour image
float64 v_px
float64[9] covariance  # of (x, y, z), row-major, camera frame, m^2
