# Written by `mvskel calibrate-noise scenes/train_calibration.yaml --duration 4.0 --preset perfect`:
# backend simulated (preset perfect), 477 captures, 1175/1175 skeletons matched to ground truth. Fitted, not tuned: docs/fusion.md section 2.
# Per joint: the inward offset (median along-ray distance from the lifted surface point to
# the true joint) and the robust spreads sigma_lateral(z) = sigma_lateral_m + lateral_per_m z
# across the ray, sigma_depth(z) = sigma_depth_m + depth_per_m2 z^2 along it (z in m).
detector:
  lifting:
    inward_offsets: true
    inward_offset_m:
      head: 0.0584  # 1004 depths, 0.1 % on another surface
      neck: 0.0839  # 1097 depths, 0.0 % on another surface
      r_shoulder: 0.0522  # 2152 depths, 2.0 % on another surface
      r_elbow: 0.0395  # 1955 depths, 0.3 % on another surface
      r_wrist: 0.0317  # 1810 depths, 0.3 % on another surface
      l_shoulder: 0.0522  # 2152 depths, 2.0 % on another surface
      l_elbow: 0.0395  # 1955 depths, 0.3 % on another surface
      l_wrist: 0.0317  # 1810 depths, 0.3 % on another surface
      r_hip: 0.0982  # 2142 depths, 0.2 % on another surface
      r_knee: 0.0587  # 2019 depths, 0.1 % on another surface
      r_ankle: 0.0391  # 1582 depths, 2.4 % on another surface
      l_hip: 0.0982  # 2142 depths, 0.2 % on another surface
      l_knee: 0.0587  # 2019 depths, 0.1 % on another surface
      l_ankle: 0.0391  # 1582 depths, 2.4 % on another surface
      chest: 0.1245  # 1129 depths, 0.0 % on another surface
tracker:
  joint_filter:
    noise:
      joints:
        head: {sigma_lateral_m: 0.0010, lateral_per_m: 0.0000, sigma_depth_m: 0.0442, depth_per_m2: 0.0029}
        neck: {sigma_lateral_m: 0.0010, lateral_per_m: 0.0000, sigma_depth_m: 0.0156, depth_per_m2: 0.0010}
        r_shoulder: {sigma_lateral_m: 0.0010, lateral_per_m: 0.0000, sigma_depth_m: 0.0091, depth_per_m2: 0.0010}
        r_elbow: {sigma_lateral_m: 0.0010, lateral_per_m: 0.0000, sigma_depth_m: 0.0096, depth_per_m2: 0.0001}
        r_wrist: {sigma_lateral_m: 0.0010, lateral_per_m: 0.0000, sigma_depth_m: 0.0038, depth_per_m2: 0.0006}
        l_shoulder: {sigma_lateral_m: 0.0010, lateral_per_m: 0.0000, sigma_depth_m: 0.0091, depth_per_m2: 0.0010}
        l_elbow: {sigma_lateral_m: 0.0010, lateral_per_m: 0.0000, sigma_depth_m: 0.0096, depth_per_m2: 0.0001}
        l_wrist: {sigma_lateral_m: 0.0010, lateral_per_m: 0.0000, sigma_depth_m: 0.0038, depth_per_m2: 0.0006}
        r_hip: {sigma_lateral_m: 0.0010, lateral_per_m: 0.0000, sigma_depth_m: 0.0238, depth_per_m2: 0.0003}
        r_knee: {sigma_lateral_m: 0.0010, lateral_per_m: 0.0000, sigma_depth_m: 0.0066, depth_per_m2: 0.0009}
        r_ankle: {sigma_lateral_m: 0.0010, lateral_per_m: 0.0000, sigma_depth_m: 0.0162, depth_per_m2: 0.0007}
        l_hip: {sigma_lateral_m: 0.0010, lateral_per_m: 0.0000, sigma_depth_m: 0.0238, depth_per_m2: 0.0003}
        l_knee: {sigma_lateral_m: 0.0010, lateral_per_m: 0.0000, sigma_depth_m: 0.0066, depth_per_m2: 0.0009}
        l_ankle: {sigma_lateral_m: 0.0010, lateral_per_m: 0.0000, sigma_depth_m: 0.0162, depth_per_m2: 0.0007}
        chest: {sigma_lateral_m: 0.0010, lateral_per_m: 0.0000, sigma_depth_m: 0.0370, depth_per_m2: 0.0000}
