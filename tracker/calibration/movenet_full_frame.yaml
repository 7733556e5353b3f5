# Written by `mvskel calibrate-noise scenes/train_calibration.yaml --duration 4.0 --backend movenet --tiling full_frame`:
# backend movenet (tiling full_frame), 477 captures, 633/643 skeletons matched to ground truth. Fitted, not tuned: docs/fusion.md section 2.
# Per joint: the inward offset (median along-ray distance from the lifted surface point to
# the true joint) and the robust spreads sigma_lateral(z) = sigma_lateral_m + lateral_per_m z
# across the ray, sigma_depth(z) = sigma_depth_m + depth_per_m2 z^2 along it (z in m).
detector:
  lifting:
    inward_offsets: true
    inward_offset_m:
      head: 0.0465  # 256 depths, 0.4 % on another surface
      neck: 0.0797  # 598 depths, 0.0 % on another surface
      r_shoulder: 0.0432  # 1101 depths, 7.8 % on another surface
      r_elbow: 0.0436  # 496 depths, 5.3 % on another surface
      r_wrist: 0.0256  # 242 depths, 4.7 % on another surface
      l_shoulder: 0.0432  # 1101 depths, 7.8 % on another surface
      l_elbow: 0.0436  # 496 depths, 5.3 % on another surface
      l_wrist: 0.0256  # 242 depths, 4.7 % on another surface
      r_hip: 0.1096  # 1243 depths, 0.9 % on another surface
      r_knee: 0.0618  # 944 depths, 2.8 % on another surface
      r_ankle: 0.0384  # 604 depths, 9.7 % on another surface
      l_hip: 0.1096  # 1243 depths, 0.9 % on another surface
      l_knee: 0.0618  # 944 depths, 2.8 % on another surface
      l_ankle: 0.0384  # 604 depths, 9.7 % on another surface
      chest: 0.1259  # 579 depths, 1.9 % on another surface
tracker:
  joint_filter:
    noise:
      joints:
        head: {sigma_lateral_m: 0.0246, lateral_per_m: 0.0000, sigma_depth_m: 0.0588, depth_per_m2: 0.0000}
        neck: {sigma_lateral_m: 0.0188, lateral_per_m: 0.0018, sigma_depth_m: 0.0370, depth_per_m2: 0.0000}
        r_shoulder: {sigma_lateral_m: 0.0030, lateral_per_m: 0.0119, sigma_depth_m: 0.1073, depth_per_m2: 0.0000}
        r_elbow: {sigma_lateral_m: 0.0137, lateral_per_m: 0.0107, sigma_depth_m: 0.0091, depth_per_m2: 0.0012}
        r_wrist: {sigma_lateral_m: 0.0063, lateral_per_m: 0.0131, sigma_depth_m: 0.0719, depth_per_m2: 0.0002}
        l_shoulder: {sigma_lateral_m: 0.0030, lateral_per_m: 0.0119, sigma_depth_m: 0.1073, depth_per_m2: 0.0000}
        l_elbow: {sigma_lateral_m: 0.0137, lateral_per_m: 0.0107, sigma_depth_m: 0.0091, depth_per_m2: 0.0012}
        l_wrist: {sigma_lateral_m: 0.0063, lateral_per_m: 0.0131, sigma_depth_m: 0.0719, depth_per_m2: 0.0002}
        r_hip: {sigma_lateral_m: 0.0047, lateral_per_m: 0.0128, sigma_depth_m: 0.0374, depth_per_m2: 0.0008}
        r_knee: {sigma_lateral_m: 0.0010, lateral_per_m: 0.0124, sigma_depth_m: 0.0142, depth_per_m2: 0.0012}
        r_ankle: {sigma_lateral_m: 0.0010, lateral_per_m: 0.0106, sigma_depth_m: 0.0267, depth_per_m2: 0.0013}
        l_hip: {sigma_lateral_m: 0.0047, lateral_per_m: 0.0128, sigma_depth_m: 0.0374, depth_per_m2: 0.0008}
        l_knee: {sigma_lateral_m: 0.0010, lateral_per_m: 0.0124, sigma_depth_m: 0.0142, depth_per_m2: 0.0012}
        l_ankle: {sigma_lateral_m: 0.0010, lateral_per_m: 0.0106, sigma_depth_m: 0.0267, depth_per_m2: 0.0013}
        chest: {sigma_lateral_m: 0.0010, lateral_per_m: 0.0137, sigma_depth_m: 0.0207, depth_per_m2: 0.0025}
