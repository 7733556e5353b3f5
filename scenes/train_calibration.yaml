# The training scene of the measurement model: `mvskel calibrate-noise` fits the inward offsets
# and the per-joint noise on it (tracker/calibration/<backend>.yaml, docs/fusion.md section 2).
# Never report figures on it, and never fit on a reported scene. It differs from them on purpose:
# a 6 x 5 m room, cameras at other heights and positions (one at mid-wall), four people of other
# heights and girths, both body kinds, other placements and clip offsets, so that depths from
# 1 to 6 m and every side of a body are sampled.
duration_s: 6
seed: 11

room:
  size_m: [6, 5]
  wall_height_m: 2.7

camera_defaults:
  model: {preset: kinect_v2, colour_resolution: qhd}
  clock: {rate_hz: 30, jitter_s: 0.001, drop_probability: 0.005}
  sensor: kinect_v2

cameras:
  - name: C0
    pose: {position: [-2.8, -2.3, 2.2], look_at: [0.3, 0.0, 0.9]}
    clock: {offset_s: 0.0}
  - name: C1
    pose: {position: [2.8, -2.3, 1.9], look_at: [-0.2, 0.3, 1.0]}
    clock: {offset_s: 0.011}
  - name: C2
    pose: {position: [2.8, 2.3, 2.5], look_at: [-0.4, -0.2, 0.8]}
    clock: {offset_s: 0.019}
  - name: C3
    pose: {position: [-2.9, 0.2, 1.7], look_at: [1.0, 0.0, 1.0]}
    clock: {offset_s: 0.027}

people:
  - name: P0
    body: {kind: human, height_m: 1.70}
    motion: {clip: "assimp:BVH/01_01.bvh", rig_map: rigs/cmu_bvh.yaml, time_offset_s: 1}
    placement:
      path:
        - {t_s: 0, xy_m: [-2.2, -1.0]}
        - {t_s: 6, xy_m: [2.2, -1.3]}
  - name: P1
    body: {kind: mannequin, height_m: 1.86, girth: 0.95}
    motion: {clip: "assimp:BVH/01_03.bvh", rig_map: rigs/cmu_bvh.yaml, time_offset_s: 2}
    placement: {xy_m: [0.9, 1.1], heading_deg: 40, keep_root_translation: false}
  - name: P2
    body: {kind: human, height_m: 1.60}
    motion: {clip: "assimp:BVH/Boxing_Toes.bvh", rig_map: rigs/boxing_toes.yaml, time_offset_s: 3}
    placement: {xy_m: [-1.3, 1.2], heading_deg: -60, keep_root_translation: false}
  - name: P3
    body: {kind: mannequin, height_m: 1.76, girth: 1.1}
    motion: {clip: "assimp:BVH/Boxing_Toes.bvh", rig_map: rigs/boxing_toes.yaml, time_offset_s: 7}
    placement: {xy_m: [1.7, -0.1], heading_deg: 150, keep_root_translation: false}
