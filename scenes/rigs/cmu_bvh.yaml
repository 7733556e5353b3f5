# CMU motion-capture clips in the cgspeed.com BVH conversion (01_01.bvh, 01_03.bvh, ...).
# Units: the CMU ASF skeletons declare `:units length 0.45`, i.e. one unit is 1/0.45 inch, and
# the BVH conversion keeps those units: 0.0254 / 0.45 = 0.056444 m per unit. (docs/rig-map.md
# shows the standing height this gives; the body is rescaled to the person's height_m anyway.)
units_m: 0.056444
up: +y         # BVH convention
forward: +z    # the rest pose's toes point along +z
# The cgspeed conversions' first frame is a T-pose with all rotations zero (a reference for
# MotionBuilder retargeting, not motion: 01_01.bvh and 01_03.bvh line 188); motion starts at frame 1.
reference_frames: 1
joints:
  # HEAD is the nose, as in the original implementation (its COCO network's nose became HEAD).
  head: {bone: Head, offset_m: [0.10, 0.0, 0.02]}
  # The Neck bone starts at the clavicles; OpenPose's neck sits between the shoulders, which
  # are 1.2 units (7 cm) above that: Neck1 starts 10 cm above it, hence -3 cm.
  neck: {bone: Neck1, offset_m: [0.0, 0.0, -0.03]}
  r_shoulder: RightArm
  r_elbow: RightForeArm
  r_wrist: RightHand
  l_shoulder: LeftArm
  l_elbow: LeftForeArm
  l_wrist: LeftHand
  r_hip: RightUpLeg
  r_knee: RightLeg
  r_ankle: RightFoot
  l_hip: LeftUpLeg
  l_knee: LeftLeg
  l_ankle: LeftFoot
  # CHEST: 1/6 m above the hip centre along the spine, where the original's chest rule puts it
  # (shared/notes/original-implementation.md). The hip centre (between the UpLeg joints) is
  # 1.79 units (10.1 cm) below the Hips node, where LowerBack starts; a 1.75 m person is 1.144x
  # the clip's 1.53 m, so 1/6 m is 14.6 cm at the clip's size: 4.5 cm above LowerBack's origin.
  # (Spine's origin, 2.04 units above the Hips node, would put it 0.30 m up.)
  chest: {bone: LowerBack, offset_m: [0.0, 0.0, 0.045]}
face:
  # COCO-17 face points from the Head bone's origin (the skull base, about ear height).
  # Offsets forward / left / up in metres: adult head anthropometry rounded to 5 mm
  # (interpupillary distance ~64 mm, head breadth ~150 mm, nose ~100 mm ahead of the ear axis).
  bone: Head
  nose: [0.100, 0.000, 0.020]
  left_eye: [0.085, 0.032, 0.055]
  right_eye: [0.085, -0.032, 0.055]
  left_ear: [0.000, 0.075, 0.030]
  right_ear: [0.000, -0.075, 0.030]
landmarks:
  head_top: EndSite_Head
  r_toe: EndSite_RightToeBase
  l_toe: EndSite_LeftToeBase
