# A manipulation region at the start of a plan, in the scene frame, with its validity then (valid_region/3).
string object          # scene object name
string element         # pushable element
float64 cx             # box centre in the scene frame (m)
float64 cy
float64 yaw            # box orientation (rad); its x axis is the element's face normal
float64 hx             # half depth along the face normal (m)
float64 hy             # half width along the face (m)
bool valid             # no other body overlaps it at the start
