# The paper's experiment (section IV): one person moving freely in the field of view of a
# network of four Kinect v2. paper_2cam.yaml and paper_1cam.yaml are the same scene seen by a
# subset of these cameras (always including C0, the reference camera), so the three runs compare
# one-, two- and four-camera fusion on identical motion.
duration_s: 20
seed: 7

room:
  size_m: [5, 5]
  wall_height_m: 2.8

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
  - name: P0
    body: {kind: mannequin, height_m: 1.75}
    motion: {clip: "assimp:BVH/01_03.bvh", rig_map: rigs/cmu_bvh.yaml}
    placement: {xy_m: [0.9, 0.9], heading_deg: 0}
