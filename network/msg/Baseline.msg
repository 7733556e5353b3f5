# A moving-average baseline of a track's joints (MAF_window).
int32 window
BaselineJoint[15] joints
