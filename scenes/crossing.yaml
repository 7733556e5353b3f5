# Two people walking past each other on lanes 0.6 m apart: around t = 4 s each hides the other
# from the cameras on his side. Tests association and track identity through mutual occlusion.
# The placement paths set where each person is; the clip animates the body.
duration_s: 8
seed: 3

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
    motion: {clip: "assimp:BVH/01_01.bvh", rig_map: rigs/cmu_bvh.yaml}
    placement:
      path:
        - {t_s: 0, xy_m: [-2.0, 0.3]}
        - {t_s: 8, xy_m: [2.0, 0.3]}
    appearance: {shirt: [40, 90, 170]}
  - name: P1
    body: {height_m: 1.70}
    motion: {clip: "assimp:BVH/01_01.bvh", rig_map: rigs/cmu_bvh.yaml, time_offset_s: 3}
    placement:
      path:
        - {t_s: 0, xy_m: [2.0, -0.3]}
        - {t_s: 8, xy_m: [-2.0, -0.3]}
    appearance: {shirt: [190, 50, 40]}
