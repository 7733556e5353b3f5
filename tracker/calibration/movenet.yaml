# Written by `mvskel calibrate-noise scenes/train_calibration.yaml --duration 4.0 --backend movenet`:
# backend movenet (tiling person_crops), 477 captures, 892/902 skeletons matched to ground truth. Fitted, not tuned: docs/fusion.md section 2.
# Per joint: the inward offset (median along-ray distance from the lifted surface point to
# the true joint) and the robust spreads sigma_lateral(z) = sigma_lateral_m + lateral_per_m z
# across the ray, sigma_depth(z) = sigma_depth_m + depth_per_m2 z^2 along it (z in m).
detector:
  lifting:
    inward_offsets: true
    inward_offset_m:
      head: 0.0525  # 547 depths, 0.5 % on another surface
      neck: 0.0808  # 827 depths, 0.1 % on another surface
      r_shoulder: 0.0490  # 1662 depths, 2.3 % on another surface
      r_elbow: 0.0419  # 1132 depths, 2.0 % on another surface
      r_wrist: 0.0328  # 853 depths, 3.3 % on another surface
      l_shoulder: 0.0490  # 1662 depths, 2.3 % on another surface
      l_elbow: 0.0419  # 1132 depths, 2.0 % on another surface
      l_wrist: 0.0328  # 853 depths, 3.3 % on another surface
      r_hip: 0.1024  # 1737 depths, 1.2 % on another surface
      r_knee: 0.0586  # 1462 depths, 3.0 % on another surface
      r_ankle: 0.0325  # 1013 depths, 3.2 % on another surface
      l_hip: 0.1024  # 1737 depths, 1.2 % on another surface
      l_knee: 0.0586  # 1462 depths, 3.0 % on another surface
      l_ankle: 0.0325  # 1013 depths, 3.2 % on another surface
      chest: 0.1148  # 778 depths, 4.5 % on another surface
tracker:
  joint_filter:
    noise:
      joints:
        head: {sigma_lateral_m: 0.0222, lateral_per_m: 0.0000, sigma_depth_m: 0.0573, depth_per_m2: 0.0000}
        neck: {sigma_lateral_m: 0.0219, lateral_per_m: 0.0000, sigma_depth_m: 0.0218, depth_per_m2: 0.0000}
        r_shoulder: {sigma_lateral_m: 0.0260, lateral_per_m: 0.0000, sigma_depth_m: 0.0160, depth_per_m2: 0.0020}
        r_elbow: {sigma_lateral_m: 0.0206, lateral_per_m: 0.0002, sigma_depth_m: 0.0125, depth_per_m2: 0.0000}
        r_wrist: {sigma_lateral_m: 0.0235, lateral_per_m: 0.0000, sigma_depth_m: 0.0228, depth_per_m2: 0.0000}
        l_shoulder: {sigma_lateral_m: 0.0260, lateral_per_m: 0.0000, sigma_depth_m: 0.0160, depth_per_m2: 0.0020}
        l_elbow: {sigma_lateral_m: 0.0206, lateral_per_m: 0.0002, sigma_depth_m: 0.0125, depth_per_m2: 0.0000}
        l_wrist: {sigma_lateral_m: 0.0235, lateral_per_m: 0.0000, sigma_depth_m: 0.0228, depth_per_m2: 0.0000}
        r_hip: {sigma_lateral_m: 0.0274, lateral_per_m: 0.0000, sigma_depth_m: 0.0308, depth_per_m2: 0.0000}
        r_knee: {sigma_lateral_m: 0.0097, lateral_per_m: 0.0014, sigma_depth_m: 0.0170, depth_per_m2: 0.0003}
        r_ankle: {sigma_lateral_m: 0.0177, lateral_per_m: 0.0000, sigma_depth_m: 0.0265, depth_per_m2: 0.0000}
        l_hip: {sigma_lateral_m: 0.0274, lateral_per_m: 0.0000, sigma_depth_m: 0.0308, depth_per_m2: 0.0000}
        l_knee: {sigma_lateral_m: 0.0097, lateral_per_m: 0.0014, sigma_depth_m: 0.0170, depth_per_m2: 0.0003}
        l_ankle: {sigma_lateral_m: 0.0177, lateral_per_m: 0.0000, sigma_depth_m: 0.0265, depth_per_m2: 0.0000}
        chest: {sigma_lateral_m: 0.0306, lateral_per_m: 0.0000, sigma_depth_m: 0.0254, depth_per_m2: 0.0010}
