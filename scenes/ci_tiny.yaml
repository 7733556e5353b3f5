# The smallest useful scene, for CI and quick end-to-end checks: two Kinect v2 in opposite corners,
# one person, two seconds (60 frames per camera).
duration_s: 2
seed: 1

room:
  size_m: [5, 5]
  wall_height_m: 2.8

cameras:
  - name: C0
    pose: {position: [-2.3, -2.3, 2.4], look_at: [0, 0, 1]}
  - name: C2
    pose: {position: [2.3, 2.3, 2.4], look_at: [0, 0, 1]}
    clock: {offset_s: 0.017}

people:
  - name: P0
    motion: {clip: "assimp:BVH/01_03.bvh", rig_map: rigs/cmu_bvh.yaml}
    placement: {xy_m: [0.8, -0.8]}
