int32 person_id
geometry_msgs/Point[15] joints
