# Written by `mvskel calibrate-noise scenes/train_calibration.yaml --duration 4.0`:
# backend simulated (preset of the scene), 477 captures, 1144/1155 skeletons matched to ground truth. Fitted, not tuned: docs/fusion.md section 2.
# Per joint: the inward offset (median along-ray distance from the lifted surface point to
# the true joint) and the robust spreads sigma_lateral(z) = sigma_lateral_m + lateral_per_m z
# across the ray, sigma_depth(z) = sigma_depth_m + depth_per_m2 z^2 along it (z in m).
detector:
  lifting:
    inward_offsets: true
    inward_offset_m:
      head: 0.0573  # 966 depths, 1.2 % on another surface
      neck: 0.0838  # 1079 depths, 0.6 % on another surface
      r_shoulder: 0.0505  # 2093 depths, 3.1 % on another surface
      r_elbow: 0.0378  # 1757 depths, 8.3 % on another surface
      r_wrist: 0.0266  # 1509 depths, 10.1 % on another surface
      l_shoulder: 0.0505  # 2093 depths, 3.1 % on another surface
      l_elbow: 0.0378  # 1757 depths, 8.3 % on another surface
      l_wrist: 0.0266  # 1509 depths, 10.1 % on another surface
      r_hip: 0.0972  # 2073 depths, 1.3 % on another surface
      r_knee: 0.0524  # 1923 depths, 3.3 % on another surface
      r_ankle: 0.0289  # 1376 depths, 11.4 % on another surface
      l_hip: 0.0972  # 2073 depths, 1.3 % on another surface
      l_knee: 0.0524  # 1923 depths, 3.3 % on another surface
      l_ankle: 0.0289  # 1376 depths, 11.4 % on another surface
      chest: 0.1461  # 968 depths, 0.1 % on another surface
tracker:
  joint_filter:
    noise:
      joints:
        head: {sigma_lateral_m: 0.0094, lateral_per_m: 0.0009, sigma_depth_m: 0.0451, depth_per_m2: 0.0030}
        neck: {sigma_lateral_m: 0.0099, lateral_per_m: 0.0000, sigma_depth_m: 0.0239, depth_per_m2: 0.0005}
        r_shoulder: {sigma_lateral_m: 0.0125, lateral_per_m: 0.0000, sigma_depth_m: 0.0093, depth_per_m2: 0.0013}
        r_elbow: {sigma_lateral_m: 0.0174, lateral_per_m: 0.0000, sigma_depth_m: 0.0152, depth_per_m2: 0.0001}
        r_wrist: {sigma_lateral_m: 0.0206, lateral_per_m: 0.0014, sigma_depth_m: 0.0085, depth_per_m2: 0.0014}
        l_shoulder: {sigma_lateral_m: 0.0125, lateral_per_m: 0.0000, sigma_depth_m: 0.0093, depth_per_m2: 0.0013}
        l_elbow: {sigma_lateral_m: 0.0174, lateral_per_m: 0.0000, sigma_depth_m: 0.0152, depth_per_m2: 0.0001}
        l_wrist: {sigma_lateral_m: 0.0206, lateral_per_m: 0.0014, sigma_depth_m: 0.0085, depth_per_m2: 0.0014}
        r_hip: {sigma_lateral_m: 0.0181, lateral_per_m: 0.0001, sigma_depth_m: 0.0319, depth_per_m2: 0.0000}
        r_knee: {sigma_lateral_m: 0.0202, lateral_per_m: 0.0000, sigma_depth_m: 0.0157, depth_per_m2: 0.0003}
        r_ankle: {sigma_lateral_m: 0.0254, lateral_per_m: 0.0000, sigma_depth_m: 0.0287, depth_per_m2: 0.0000}
        l_hip: {sigma_lateral_m: 0.0181, lateral_per_m: 0.0001, sigma_depth_m: 0.0319, depth_per_m2: 0.0000}
        l_knee: {sigma_lateral_m: 0.0202, lateral_per_m: 0.0000, sigma_depth_m: 0.0157, depth_per_m2: 0.0003}
        l_ankle: {sigma_lateral_m: 0.0254, lateral_per_m: 0.0000, sigma_depth_m: 0.0287, depth_per_m2: 0.0000}
        chest: {sigma_lateral_m: 0.0309, lateral_per_m: 0.0000, sigma_depth_m: 0.0367, depth_per_m2: 0.0024}
