# What the reasoner needs to know of one body at time t.
string name            # scene individual name, as in the scene file and OWL
float64 x              # position in the world plane (m)
float64 y
float64 yaw            # orientation about z (rad)
float64 half_x         # bounding-box half extents in the body frame (m), from URDF
float64 half_y
float64 half_z
float64 mass           # kg, from URDF
bool anchored          # fixed to the world by its URDF
