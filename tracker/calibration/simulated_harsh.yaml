# Written by `mvskel calibrate-noise scenes/train_calibration.yaml --duration 4.0 --preset harsh`:
# backend simulated (preset harsh), 477 captures, 978/1014 skeletons matched to ground truth. Fitted, not tuned: docs/fusion.md section 2.
# Per joint: the inward offset (median along-ray distance from the lifted surface point to
# the true joint) and the robust spreads sigma_lateral(z) = sigma_lateral_m + lateral_per_m z
# across the ray, sigma_depth(z) = sigma_depth_m + depth_per_m2 z^2 along it (z in m).
detector:
  lifting:
    inward_offsets: true
    inward_offset_m:
      head: 0.0523  # 744 depths, 2.1 % on another surface
      neck: 0.0828  # 882 depths, 0.6 % on another surface
      r_shoulder: 0.0481  # 1607 depths, 4.5 % on another surface
      r_elbow: 0.0357  # 1196 depths, 12.8 % on another surface
      r_wrist: 0.0205  # 846 depths, 13.4 % on another surface
      l_shoulder: 0.0481  # 1607 depths, 4.5 % on another surface
      l_elbow: 0.0357  # 1196 depths, 12.8 % on another surface
      l_wrist: 0.0205  # 846 depths, 13.4 % on another surface
      r_hip: 0.0945  # 1661 depths, 1.5 % on another surface
      r_knee: 0.0467  # 1405 depths, 4.5 % on another surface
      r_ankle: 0.0225  # 899 depths, 18.0 % on another surface
      l_hip: 0.0945  # 1661 depths, 1.5 % on another surface
      l_knee: 0.0467  # 1405 depths, 4.5 % on another surface
      l_ankle: 0.0225  # 899 depths, 18.0 % on another surface
      chest: 0.1437  # 714 depths, 0.1 % on another surface
tracker:
  joint_filter:
    noise:
      joints:
        head: {sigma_lateral_m: 0.0184, lateral_per_m: 0.0018, sigma_depth_m: 0.0364, depth_per_m2: 0.0046}
        neck: {sigma_lateral_m: 0.0195, lateral_per_m: 0.0000, sigma_depth_m: 0.0201, depth_per_m2: 0.0011}
        r_shoulder: {sigma_lateral_m: 0.0226, lateral_per_m: 0.0008, sigma_depth_m: 0.0059, depth_per_m2: 0.0021}
        r_elbow: {sigma_lateral_m: 0.0345, lateral_per_m: 0.0000, sigma_depth_m: 0.0197, depth_per_m2: 0.0005}
        r_wrist: {sigma_lateral_m: 0.0331, lateral_per_m: 0.0039, sigma_depth_m: 0.0196, depth_per_m2: 0.0023}
        l_shoulder: {sigma_lateral_m: 0.0226, lateral_per_m: 0.0008, sigma_depth_m: 0.0059, depth_per_m2: 0.0021}
        l_elbow: {sigma_lateral_m: 0.0345, lateral_per_m: 0.0000, sigma_depth_m: 0.0197, depth_per_m2: 0.0005}
        l_wrist: {sigma_lateral_m: 0.0331, lateral_per_m: 0.0039, sigma_depth_m: 0.0196, depth_per_m2: 0.0023}
        r_hip: {sigma_lateral_m: 0.0317, lateral_per_m: 0.0016, sigma_depth_m: 0.0400, depth_per_m2: 0.0000}
        r_knee: {sigma_lateral_m: 0.0402, lateral_per_m: 0.0000, sigma_depth_m: 0.0264, depth_per_m2: 0.0000}
        r_ankle: {sigma_lateral_m: 0.0358, lateral_per_m: 0.0033, sigma_depth_m: 0.0465, depth_per_m2: 0.0000}
        l_hip: {sigma_lateral_m: 0.0317, lateral_per_m: 0.0016, sigma_depth_m: 0.0400, depth_per_m2: 0.0000}
        l_knee: {sigma_lateral_m: 0.0402, lateral_per_m: 0.0000, sigma_depth_m: 0.0264, depth_per_m2: 0.0000}
        l_ankle: {sigma_lateral_m: 0.0358, lateral_per_m: 0.0033, sigma_depth_m: 0.0465, depth_per_m2: 0.0000}
        chest: {sigma_lateral_m: 0.0365, lateral_per_m: 0.0000, sigma_depth_m: 0.0225, depth_per_m2: 0.0038}
