# The demo scene: four Kinect v2 high in the corners of a 5 x 5 m room, looking at its centre,
# and two people performing CMU motion-capture clips. docs/scene-format.md describes every key.
# The people are the textured assimp test human (body kind `human`), not the faceless mannequin:
# on the mannequins MoveNet labels 3-6 of 24 people seen from behind as facing the camera, on the
# human 0-1 of 23 (tests/pipeline/rendered_frames_test.cpp, docs/cnn-backend.md).
duration_s: 10
seed: 1

room:
  size_m: [5, 5]
  wall_height_m: 2.8

# What every camera gets unless it says otherwise. The Kinects are not synchronised: each has
# its own phase (offset_s), a little capture jitter and the occasional dropped frame.
camera_defaults:
  model: {preset: kinect_v2, colour_resolution: qhd}
  clock: {rate_hz: 30, jitter_s: 0.001, drop_probability: 0.005}
  sensor: kinect_v2

cameras:
  - name: C0
    pose: {position: [-2.3, -2.3, 2.4], look_at: [0, 0, 1]}
    clock: {offset_s: 0.0}
  - name: C1
    pose: {position: [2.3, -2.3, 2.4], look_at: [0, 0, 1]}
    clock: {offset_s: 0.009}
  - name: C2
    pose: {position: [2.3, 2.3, 2.4], look_at: [0, 0, 1]}
    clock: {offset_s: 0.017}
  - name: C3
    pose: {position: [-2.3, 2.3, 2.4], look_at: [0, 0, 1]}
    clock: {offset_s: 0.026}

people:
  # CMU 01_01 jumps forward about 3.7 m in its first 8 s: it starts near one wall and crosses the room.
  - name: P0
    body: {kind: human, height_m: 1.78}
    motion: {clip: "assimp:BVH/01_01.bvh", rig_map: rigs/cmu_bvh.yaml}
    placement: {xy_m: [-1.0, 1.85], heading_deg: 0}
    appearance: {shirt: [40, 90, 170], trousers: [50, 50, 60]}
  # CMU 01_03 moves within about 1.6 m x 1.6 m.
  - name: P1
    body: {kind: human, height_m: 1.65}
    motion: {clip: "assimp:BVH/01_03.bvh", rig_map: rigs/cmu_bvh.yaml}
    placement: {xy_m: [1.6, -1.0], heading_deg: 0}
    appearance: {shirt: [190, 50, 40], trousers: [30, 40, 80]}

# Beyond the paper: each lifted joint, a point on the body's surface, is moved along its viewing
# ray by a per-joint inward offset (docs/detector.md). The offsets are held out from this scene:
# `mvskel calibrate-offsets` on scenes/five_people.yaml with every body `kind: human` (3 s, 1020
# skeletons), left and right averaged. On this scene's 10 s with MoveNet they take the UKF's
# MPJPE from 129.0 to 99.6 mm and PCK@100 from 27.8 to 37.3 % (remove this section to compare).
detector:
  lifting:
    inward_offsets: true
    inward_offset_m: {head: 0.068, neck: 0.095, chest: 0.110,
                      r_shoulder: 0.073, r_elbow: 0.048, r_wrist: 0.038, r_hip: 0.136, r_knee: 0.067, r_ankle: 0.037,
                      l_shoulder: 0.073, l_elbow: 0.048, l_wrist: 0.038, l_hip: 0.136, l_knee: 0.067, l_ankle: 0.037}
