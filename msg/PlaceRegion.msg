# Where a held object may be put down (place_region/3), as an oriented box in the world frame.
string object          # scene object name
string kind            # "target": the task's target region; "floor": a free cell of the world bounds
float64 cx             # box centre (m)
float64 cy
float64 yaw            # box orientation (rad)
float64 hx             # half extents (m)
float64 hy
