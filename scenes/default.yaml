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
  # CMU 01_01 walks about 4.2 m along its forward axis (world +x at heading 0) in 10 s: it starts
  # near the -x wall and stops short of the +x one, 1.4 m from the +y wall so the corner cameras
  # above that wall keep its head in view.
  - name: P0
    body: {kind: human, height_m: 1.78}
    motion: {clip: "assimp:BVH/01_01.bvh", rig_map: rigs/cmu_bvh.yaml}
    placement: {xy_m: [-1.9, 1.1], heading_deg: 0}
    appearance: {shirt: [40, 90, 170], trousers: [50, 50, 60]}
  # CMU 01_03 moves within about 1.7 m x 1.6 m, toward -x and -y of its start over the first 3 s:
  # started at (1.0, 0.6) it stays within x -0.7..1.0, y -1.0..0.6, where three or four cameras
  # see it (started at (1.6, -1.0) it walked under C0 and C1, out of their view and past the
  # 4.5 m depth range of C2 and C3, and had no track from 1.5 to 5.1 s).
  - name: P1
    body: {kind: human, height_m: 1.65}
    motion: {clip: "assimp:BVH/01_03.bvh", rig_map: rigs/cmu_bvh.yaml}
    placement: {xy_m: [1.0, 0.6], heading_deg: 0}
    appearance: {shirt: [190, 50, 40], trousers: [30, 40, 80]}
