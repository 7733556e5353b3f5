# paper_4cam.yaml seen by two of its cameras, C0 and C2 (opposite corners): the paper's
# "2-camera network". Same room, person, motion and seed; only the camera list differs.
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
  - name: C2
    pose: {position: [2.3, 2.3, 2.4], look_at: [0, 0, 1]}
    clock: {offset_s: 0.017}

people:
  - name: P0
    body: {kind: mannequin, height_m: 1.75}
    motion: {clip: "assimp:BVH/01_03.bvh", rig_map: rigs/cmu_bvh.yaml}
    placement: {xy_m: [0.9, 0.9], heading_deg: 0}
