# Deliberately broken scene for test_scene.cpp: the goal lies inside the anchored wall_east
# The paper's experiment: a room, a spherical robot and a car-like body lying on the goal region.
# Geometry and inertia are in the URDF files, semantics in paper_room.owl.
name: paper_room
ontology: ../../../scenes/paper_room/paper_room.owl
bounds: {x: [-3.5, 3.5], y: [-2.5, 2.5]}
physics: {friction: 0.5, gravity: 9.81, step: 0.01, cfm: 1.0e-5, erp: 0.2}
goal: [3.1, 0.6]
bodies:
  - {name: robot,      urdf: ../../../scenes/models/robot.urdf,      pose: [-2.2, -1.2, 0.0]}
  - {name: car,        urdf: ../../../scenes/models/car.urdf,        pose: [1.2, 0.6, 0.0]}
  - {name: wall_north, urdf: ../../../scenes/models/wall_long.urdf,  pose: [0.0, 2.1, 0.0]}
  - {name: wall_south, urdf: ../../../scenes/models/wall_long.urdf,  pose: [0.0, -2.1, 0.0]}
  - {name: wall_east,  urdf: ../../../scenes/models/wall_short.urdf, pose: [3.1, 0.0, 0.0]}
  - {name: wall_west,  urdf: ../../../scenes/models/wall_short.urdf, pose: [-3.1, 0.0, 0.0]}
