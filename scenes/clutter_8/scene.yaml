# Eight manipulatable bodies: clutter_4 plus three crates and a second cart.
# Written by scripts/make_scenes; geometry and inertia are in ../models.
name: clutter_8
ontology: clutter_8.owl
bounds: {x: [-3.5, 3.5], y: [-2.5, 2.5]}
physics: {friction: 0.5, gravity: 9.81, step: 0.01, cfm: 1.0e-5, erp: 0.2}
goal: [1.2, 0.6]
bodies:
  - {name: robot, urdf: ../models/robot.urdf, pose: [-2.2, -1.2, 0.0]}
  - {name: car, urdf: ../models/car.urdf, pose: [1.2, 0.6, 0.0]}
  - {name: crate_1, urdf: ../models/crate.urdf, pose: [0.45, 0.6, 0.0]}
  - {name: crate_2, urdf: ../models/crate.urdf, pose: [-1.0, 0.5, 0.0]}
  - {name: crate_3, urdf: ../models/crate.urdf, pose: [0.0, -1.0, 0.0]}
  - {name: crate_4, urdf: ../models/crate.urdf, pose: [1.2, -1.2, 0.0]}
  - {name: crate_5, urdf: ../models/crate.urdf, pose: [-0.5, 1.5, 0.0]}
  - {name: cart_1, urdf: ../models/car.urdf, pose: [-1.2, -1.6, 0.0]}
  - {name: cart_2, urdf: ../models/car.urdf, pose: [2.4, -1.2, 0.0]}
  - {name: wall_north, urdf: ../models/wall_long.urdf, pose: [0.0, 2.1, 0.0]}
  - {name: wall_south, urdf: ../models/wall_long.urdf, pose: [0.0, -2.1, 0.0]}
  - {name: wall_east, urdf: ../models/wall_short.urdf, pose: [3.1, 0.0, 0.0]}
  - {name: wall_west, urdf: ../models/wall_short.urdf, pose: [-3.1, 0.0, 0.0]}
