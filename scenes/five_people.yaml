# Five people seen by four Kinect v2 (the paper's figure 2 situation): crowding, mutual
# occlusion, and people partly outside some views. Clips repeat with different time offsets,
# speeds and headings so no two people move alike.
duration_s: 15
seed: 5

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
  # Crosses the room along its left side (01_01 travels ~3.7 m in 8 s).
  - name: P0
    body: {height_m: 1.80}
    # 01_01 walks about 4.3 m along +x (its forward at heading 0), turns at about 10 s and walks
    # back: from x = -2.0 it stays inside the room (from -1.6 it walked through the +x wall).
    motion: {clip: "assimp:BVH/01_01.bvh", rig_map: rigs/cmu_bvh.yaml}
    placement: {xy_m: [-2.0, 1.85]}
  - name: P1
    body: {height_m: 1.62}
    motion: {clip: "assimp:BVH/01_03.bvh", rig_map: rigs/cmu_bvh.yaml, time_offset_s: 0}
    # 01_03 moves up to 1.9 m toward -x and 1.8 m toward -y of its start: from (1.7, 0.0) it stays
    # in the cameras' view (from (1.6, -1.0) it walked through the -y wall under C0 and C1).
    placement: {xy_m: [1.7, 0.0]}
  # Boxing_Toes is in centimetres and moves within ~0.7 m x 1 m.
  - name: P2
    body: {height_m: 1.72}
    motion: {clip: "assimp:BVH/Boxing_Toes.bvh", rig_map: rigs/boxing_toes.yaml}
    placement: {xy_m: [0.2, 1.5]}
  # Two people performing in place (horizontal root motion removed).
  - name: P3
    body: {height_m: 1.68, girth: 1.15}
    motion: {clip: "assimp:BVH/01_03.bvh", rig_map: rigs/cmu_bvh.yaml, time_offset_s: 5, speed: 0.9}
    placement: {xy_m: [-0.3, -1.2], heading_deg: 90, keep_root_translation: false}
  - name: P4
    body: {height_m: 1.85, girth: 0.9}
    motion: {clip: "assimp:BVH/Boxing_Toes.bvh", rig_map: rigs/boxing_toes.yaml, time_offset_s: 10}
    placement: {xy_m: [1.6, 1.0], heading_deg: -120, keep_root_translation: false}
