# A corridor: pushing the car from its rear jams it against the east wall; the robot must squeeze past it and push from the front.
# Written by scripts/make_scenes; geometry and inertia are in ../models.
name: corridor
ontology: corridor.owl
bounds: {x: [-3.5, 3.5], y: [-1.2, 1.2]}
physics: {friction: 0.5, gravity: 9.81, step: 0.01, cfm: 1.0e-5, erp: 0.2}
goal: [1.9, 0.0]
bodies:
  - {name: robot, urdf: ../models/robot.urdf, pose: [-2.2, 0.0, 0.0]}
  - {name: car, urdf: ../models/car.urdf, pose: [1.9, 0.0, 0.0]}
  - {name: wall_north, urdf: ../models/corridor_long.urdf, pose: [0.0, 0.9, 0.0]}
  - {name: wall_south, urdf: ../models/corridor_long.urdf, pose: [0.0, -0.9, 0.0]}
  - {name: wall_east, urdf: ../models/corridor_end.urdf, pose: [3.1, 0.0, 0.0]}
  - {name: wall_west, urdf: ../models/corridor_end.urdf, pose: [-3.1, 0.0, 0.0]}
