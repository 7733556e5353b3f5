int32 person_id
geometry_msgs/Point[15] p_world_m
geometry_msgs/Point[15] p_colour_m
float64[30] uv_colour_px  # (u, v) per joint
float64[30] uv_depth_px
uint8[15] visibility  # 0 visible, 1 out of view, 2 occluded by another, 3 self-occluded
int32 mask_area_px
