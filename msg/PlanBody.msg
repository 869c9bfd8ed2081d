# A body of the planned scene as it stands at the start (geometry from its URDF, pose from scene.yaml).
string name            # scene body name
string shape           # box, sphere or cylinder
float64 size_x         # extent along the body's x axis (m); a sphere's or cylinder's diameter
float64 size_y         # extent along the body's y axis (m)
float64 size_z         # height (m)
float64 x              # start pose in the scene frame (m, m, rad)
float64 y
float64 yaw
bool anchored          # fixed to the world in its URDF
