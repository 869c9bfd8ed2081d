# Scaling family: 1 manipulatable bodies, the car on the goal and 0 free crates at rest in the storage hall north of it, out of the way.
# Written by scripts/make_scenes; geometry and inertia are in ../models.
name: scale_1
ontology: scale_1.owl
bounds: {x: [-3.5, 3.5], y: [-2.5, 7.7]}
physics: {friction: 0.5, gravity: 9.81, step: 0.01, cfm: 1.0e-5, erp: 0.2}
goal: [1.2, 0.6]
bodies:
  - {name: robot, urdf: ../models/robot.urdf, pose: [-2.2, -1.2, 0.0]}
  - {name: car, urdf: ../models/car.urdf, pose: [1.2, 0.6, 0.0]}
  - {name: wall_north, urdf: ../models/wall_long.urdf, pose: [0.0, 7.3, 0.0]}
  - {name: wall_south, urdf: ../models/wall_long.urdf, pose: [0.0, -2.1, 0.0]}
  - {name: wall_east, urdf: ../models/wall_storage.urdf, pose: [3.1, 2.6, 0.0]}
  - {name: wall_west, urdf: ../models/wall_storage.urdf, pose: [-3.1, 2.6, 0.0]}
