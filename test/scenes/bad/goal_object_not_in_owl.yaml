# Deliberately broken scene for test_scene.cpp / test_carrying.cpp: an object goal whose OWL asks the robot to reach the goal
name: carry_to_target
ontology: ../../../scenes/blocked_front/blocked_front.owl
bounds: {x: [-3.5, 3.5], y: [-2.5, 2.5]}
physics: {friction: 0.5, gravity: 9.81, step: 0.01, cfm: 1.0e-5, erp: 0.2}
goal: {object: crate_1, position: [1.8, 0.5], radius: 0.35}
bodies:
  - {name: robot,      urdf: ../../../scenes/models/robot.urdf,      pose: [-2.2, -1.2, 0.0]}
  - {name: car,        urdf: ../../../scenes/models/car.urdf,        pose: [0.0, -1.4, 0.0]}
  - {name: crate_1,    urdf: ../../../scenes/models/crate.urdf,      pose: [-1.5, 0.0, 0.0]}
  - {name: wall_north, urdf: ../../../scenes/models/wall_long.urdf,  pose: [0.0, 2.1, 0.0]}
  - {name: wall_south, urdf: ../../../scenes/models/wall_long.urdf,  pose: [0.0, -2.1, 0.0]}
  - {name: wall_east,  urdf: ../../../scenes/models/wall_short.urdf, pose: [3.1, 0.0, 0.0]}
  - {name: wall_west,  urdf: ../../../scenes/models/wall_short.urdf, pose: [-3.1, 0.0, 0.0]}
