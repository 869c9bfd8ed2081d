# The manipulation region of a pushable element (or, from grasp_regions, the grasp region of an element that
# admits pick), as an oriented box in the object's frame.
string object          # scene object name
string element         # the element
float64 cx             # box centre in the object frame (m)
float64 cy
float64 yaw            # box orientation in the object frame (rad); its x axis is the face normal
float64 hx             # half depth along the face normal (m)
float64 hy             # half width along the face (m)
