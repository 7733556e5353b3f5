# A held-out crowd: used only to confirm fusion changes chosen elsewhere, never to choose them.
# Four people (other heights, girths, time offsets, speeds, headings and places than any other
# scene; the three stored clips are all there are) seen by four Kinect v2 at other heights.
duration_s: 10
seed: 17

room:
  size_m: [5, 5]
  wall_height_m: 2.8

camera_defaults:
  model: {preset: kinect_v2, colour_resolution: qhd}
  clock: {rate_hz: 30, jitter_s: 0.001, drop_probability: 0.005}
  sensor: kinect_v2

cameras:
  - name: C0
    pose: {position: [0.0, -2.4, 2.2], look_at: [0, 0, 1]}
    clock: {offset_s: 0.0}
  - name: C1
    pose: {position: [2.4, 0.0, 2.6], look_at: [0, 0, 1]}
    clock: {offset_s: 0.012}
  - name: C2
    pose: {position: [0.0, 2.4, 2.2], look_at: [0, 0, 1]}
    clock: {offset_s: 0.021}
  - name: C3
    pose: {position: [-2.4, 0.0, 2.6], look_at: [0, 0, 1]}
    clock: {offset_s: 0.029}

people:
  # 01_01 at 0.8x speed walks about 3 m along +y (heading 90) in 10 s.
  - name: H0
    body: {height_m: 1.74, girth: 1.05}
    motion: {clip: "assimp:BVH/01_01.bvh", rig_map: rigs/cmu_bvh.yaml, speed: 0.8, time_offset_s: 1}
    placement: {xy_m: [-1.2, -1.6], heading_deg: 90}
  - name: H1
    body: {height_m: 1.58}
    motion: {clip: "assimp:BVH/Boxing_Toes.bvh", rig_map: rigs/boxing_toes.yaml, time_offset_s: 4, speed: 1.1}
    placement: {xy_m: [0.9, -0.6], heading_deg: 150, keep_root_translation: false}
  - name: H2
    body: {height_m: 1.90, girth: 0.95}
    motion: {clip: "assimp:BVH/01_03.bvh", rig_map: rigs/cmu_bvh.yaml, time_offset_s: 2, speed: 1.1}
    placement: {xy_m: [0.3, 0.9], heading_deg: -60, keep_root_translation: false}
  - name: H3
    body: {height_m: 1.66, girth: 1.1}
    motion: {clip: "assimp:BVH/Boxing_Toes.bvh", rig_map: rigs/boxing_toes.yaml, time_offset_s: 7, speed: 0.9}
    placement: {xy_m: [-0.5, 0.2], heading_deg: 30, keep_root_translation: false}
