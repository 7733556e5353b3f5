# assimp-testmodels BVH/Boxing_Toes.bvh (a 100 Hz boxing clip, differently named bones).
# Units: centimetres (thigh 42.2, shin 43.4, hips to head top 81: a 1.73 m skeleton).
units_m: 0.01
up: +y
forward: +z    # the toes point along +z
joints:
  # HEAD is the nose. The Head bone starts 11 cm above the shoulder line (jaw level).
  head: {bone: Head, offset_m: [0.10, 0.0, 0.07]}
  neck: Neck
  r_shoulder: RightShoulder
  r_elbow: RightElbow
  r_wrist: RightWrist
  l_shoulder: LeftShoulder
  l_elbow: LeftElbow
  l_wrist: LeftWrist
  r_hip: RightHip
  r_knee: RightKnee
  r_ankle: RightAnkle
  l_hip: LeftHip
  l_knee: LeftKnee
  l_ankle: LeftAnkle
  # 1/6 m above the hip centre (the original's chest rule); Ab starts 8.3 cm above the hips.
  chest: {bone: Ab, offset_m: [0.0, 0.0, 0.084]}
face:
  bone: Head
  nose: [0.100, 0.000, 0.070]
  left_eye: [0.085, 0.032, 0.100]
  right_eye: [0.085, -0.032, 0.100]
  left_ear: [0.000, 0.075, 0.075]
  right_ear: [0.000, -0.075, 0.075]
landmarks:
  head_top: EndSite_Head
  r_toe: EndSite_RightToes
  l_toe: EndSite_LeftToes
