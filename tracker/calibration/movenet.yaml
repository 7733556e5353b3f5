# Written by `mvskel calibrate-noise scenes/train_calibration.yaml --duration 4.0 --backend movenet`:
# backend movenet, 477 captures, 634/644 skeletons matched to ground truth. Fitted, not tuned: docs/fusion.md section 2.
# Per joint: the inward offset (median along-ray distance from the lifted surface point to
# the true joint) and the robust spreads sigma_lateral(z) = sigma_lateral_m + lateral_per_m z
# across the ray, sigma_depth(z) = sigma_depth_m + depth_per_m2 z^2 along it (z in m).
detector:
  lifting:
    inward_offsets: true
    inward_offset_m:
      head: 0.0465  # 256 depths, 0.4 % on another surface
      neck: 0.0800  # 598 depths, 0.0 % on another surface
      r_shoulder: 0.0434  # 1100 depths, 7.9 % on another surface
      r_elbow: 0.0436  # 497 depths, 5.3 % on another surface
      r_wrist: 0.0254  # 242 depths, 4.7 % on another surface
      l_shoulder: 0.0434  # 1100 depths, 7.9 % on another surface
      l_elbow: 0.0436  # 497 depths, 5.3 % on another surface
      l_wrist: 0.0254  # 242 depths, 4.7 % on another surface
      r_hip: 0.1095  # 1245 depths, 0.9 % on another surface
      r_knee: 0.0618  # 946 depths, 2.8 % on another surface
      r_ankle: 0.0384  # 606 depths, 9.7 % on another surface
      l_hip: 0.1095  # 1245 depths, 0.9 % on another surface
      l_knee: 0.0618  # 946 depths, 2.8 % on another surface
      l_ankle: 0.0384  # 606 depths, 9.7 % on another surface
      chest: 0.1260  # 578 depths, 2.0 % on another surface
tracker:
  joint_filter:
    noise:
      joints:
        head: {sigma_lateral_m: 0.0246, lateral_per_m: 0.0000, sigma_depth_m: 0.0586, depth_per_m2: 0.0000}
        neck: {sigma_lateral_m: 0.0188, lateral_per_m: 0.0018, sigma_depth_m: 0.0344, depth_per_m2: 0.0000}
        r_shoulder: {sigma_lateral_m: 0.0035, lateral_per_m: 0.0117, sigma_depth_m: 0.1074, depth_per_m2: 0.0000}
        r_elbow: {sigma_lateral_m: 0.0134, lateral_per_m: 0.0108, sigma_depth_m: 0.0093, depth_per_m2: 0.0012}
        r_wrist: {sigma_lateral_m: 0.0063, lateral_per_m: 0.0131, sigma_depth_m: 0.0741, depth_per_m2: 0.0000}
        l_shoulder: {sigma_lateral_m: 0.0035, lateral_per_m: 0.0117, sigma_depth_m: 0.1074, depth_per_m2: 0.0000}
        l_elbow: {sigma_lateral_m: 0.0134, lateral_per_m: 0.0108, sigma_depth_m: 0.0093, depth_per_m2: 0.0012}
        l_wrist: {sigma_lateral_m: 0.0063, lateral_per_m: 0.0131, sigma_depth_m: 0.0741, depth_per_m2: 0.0000}
        r_hip: {sigma_lateral_m: 0.0045, lateral_per_m: 0.0129, sigma_depth_m: 0.0377, depth_per_m2: 0.0008}
        r_knee: {sigma_lateral_m: 0.0010, lateral_per_m: 0.0124, sigma_depth_m: 0.0147, depth_per_m2: 0.0012}
        r_ankle: {sigma_lateral_m: 0.0010, lateral_per_m: 0.0104, sigma_depth_m: 0.0267, depth_per_m2: 0.0013}
        l_hip: {sigma_lateral_m: 0.0045, lateral_per_m: 0.0129, sigma_depth_m: 0.0377, depth_per_m2: 0.0008}
        l_knee: {sigma_lateral_m: 0.0010, lateral_per_m: 0.0124, sigma_depth_m: 0.0147, depth_per_m2: 0.0012}
        l_ankle: {sigma_lateral_m: 0.0010, lateral_per_m: 0.0104, sigma_depth_m: 0.0267, depth_per_m2: 0.0013}
        chest: {sigma_lateral_m: 0.0010, lateral_per_m: 0.0137, sigma_depth_m: 0.0210, depth_per_m2: 0.0025}
