# Two occupiers of the goal: the car, to push (it is too big to pick), and a crate beside it between two pillars, to carry: pushed from its only free side it would go into the car.
# Written by scripts/make_scenes; geometry and inertia are in ../models.
name: mixed
ontology: mixed.owl
bounds: {x: [-3.5, 3.5], y: [-2.5, 2.5]}
physics: {friction: 0.5, gravity: 9.81, step: 0.01, cfm: 1.0e-5, erp: 0.2}
goal: [1.2, 0.6]
bodies:
  - {name: robot, urdf: ../models/robot.urdf, pose: [-2.2, -1.2, 0.0]}
  - {name: car, urdf: ../models/car.urdf, pose: [1.2, 0.6, 0.0]}
  - {name: crate_1, urdf: ../models/crate.urdf, pose: [1.2, 1.01, 0.0]}
  - {name: pillar_1, urdf: ../models/pillar.urdf, pose: [0.78, 1.01, 0.0]}
  - {name: pillar_2, urdf: ../models/pillar.urdf, pose: [1.62, 1.01, 0.0]}
  - {name: wall_north, urdf: ../models/wall_long.urdf, pose: [0.0, 2.1, 0.0]}
  - {name: wall_south, urdf: ../models/wall_long.urdf, pose: [0.0, -2.1, 0.0]}
  - {name: wall_east, urdf: ../models/wall_short.urdf, pose: [3.1, 0.0, 0.0]}
  - {name: wall_west, urdf: ../models/wall_short.urdf, pose: [-3.1, 0.0, 0.0]}
