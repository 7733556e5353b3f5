# Rest-pose landmarks of assimp-testmodels Collada/human.zae (an A-pose, 1.66 m, no bones), in the
# mesh's own frame: x = the figure's left, y up, z forward, metres. Measured from the mesh's
# cross-sections (centres of the limbs' slices; knee and ankle at the narrowest slices; hip
# joints 8 cm above the crotch; shoulders at the top of the arm's slice line; eyes at the centres
# of the eye meshes). The mesh is rigged to any clip through these points (docs/humans.md).
units_m: 1.0
up: +y
forward: +z
points:
  head: [0.000, 1.515, 0.150]        # nose tip
  neck: [0.000, 1.370, 0.000]
  r_shoulder: [-0.175, 1.345, 0.000]
  r_elbow: [-0.340, 1.115, 0.040]
  r_wrist: [-0.455, 0.995, 0.200]
  l_shoulder: [0.175, 1.345, 0.000]
  l_elbow: [0.340, 1.115, 0.040]
  l_wrist: [0.455, 0.995, 0.200]
  r_hip: [-0.088, 0.850, 0.020]
  r_knee: [-0.150, 0.470, 0.020]
  r_ankle: [-0.185, 0.085, 0.000]
  l_hip: [0.088, 0.850, 0.020]
  l_knee: [0.150, 0.470, 0.020]
  l_ankle: [0.185, 0.085, 0.000]
  chest: [0.000, 1.017, 0.020]       # 1/6 m above the hip centre (the rig maps' convention)
  head_top: [0.000, 1.660, 0.030]
  r_hand_tip: [-0.525, 0.910, 0.258]
  l_hand_tip: [0.525, 0.910, 0.258]
  r_toe: [-0.190, 0.010, 0.195]
  l_toe: [0.190, 0.010, 0.195]
  nose: [0.000, 1.515, 0.150]
  left_eye: [0.032, 1.553, 0.126]
  right_eye: [-0.032, 1.553, 0.126]
  left_ear: [0.080, 1.530, 0.000]
  right_ear: [-0.080, 1.530, 0.000]
