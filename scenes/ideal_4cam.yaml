# The paper_4cam.yaml experiment with the sensor and the 2D detector taken out of the error: the
# `ideal` sensor (exact depth) and the `perfect` simulated detector (the exact 2D joints of the
# visible ones). What is left is the lifting (a depth on the body surface, not at the joint) and
# the fusion; docs/paper-table.md reports it.
duration_s: 20
seed: 7

room:
  size_m: [5, 5]
  wall_height_m: 2.8

camera_defaults:
  model: {preset: kinect_v2, colour_resolution: qhd}
  clock: {rate_hz: 30, jitter_s: 0.001, drop_probability: 0.005}
  sensor: ideal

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

detector:
  backend: simulated
  simulated: {preset: perfect}
