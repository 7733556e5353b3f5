# One person seen by one camera. Joints are the paper's 15 (MPI_15: head, neck, r_shoulder,
# r_elbow, r_wrist, l_shoulder, l_elbow, l_wrist, r_hip, r_knee, r_ankle, l_hip, l_knee, l_ankle,
# chest).
uint8 skeleton_type  # 0: MPI_15
Joint3D[15] joints
float32 confidence  # the person's score
