# Depth-noise study on the paper's scene (docs/sweep.md): Kinect v2 axial depth noise scaled x0 /
# x4 / x16, seen by the first 1, 2 or 4 cameras of paper_4cam.yaml (C0, C0-C1, C0-C3), with the
# simulated 2D detector at its three presets. 3 x 3 x 3 = 27 runs of 2 simulated seconds.
#   mvskel sweep scenes/sweeps/noise_vs_cameras.yaml -o noise_vs_cameras
scene: ../paper_4cam.yaml
duration_s: 2
backend: simulated
axes:
  - name: noise_scale
    path: cameras[*].sensor.depth.axial_scale
    values: [0, 4, 16]
  - name: cameras
    camera_count: [1, 2, 4]
  - name: detector
    path: detector.simulated.preset
    values: [perfect, openpose_like, harsh]
plots: [UKF_mpjpe_mm, MAF_30_mpjpe_mm, UKF_reproj_c0_px, mota]
