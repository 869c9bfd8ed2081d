# Scaling family: 16 manipulatable bodies, the car on the goal and 15 free crates at rest in the storage hall north of it, out of the way.
# Written by scripts/make_scenes; geometry and inertia are in ../models.
name: scale_16
ontology: scale_16.owl
bounds: {x: [-3.5, 3.5], y: [-2.5, 7.7]}
physics: {friction: 0.5, gravity: 9.81, step: 0.01, cfm: 1.0e-5, erp: 0.2}
goal: [1.2, 0.6]
bodies:
  - {name: robot, urdf: ../models/robot.urdf, pose: [-2.2, -1.2, 0.0]}
  - {name: car, urdf: ../models/car.urdf, pose: [1.2, 0.6, 0.0]}
  - {name: crate_1, urdf: ../models/crate.urdf, pose: [-2.7, 1.6, 0.0]}
  - {name: crate_2, urdf: ../models/crate.urdf, pose: [-2.3400000000000003, 1.6, 0.0]}
  - {name: crate_3, urdf: ../models/crate.urdf, pose: [-1.9800000000000002, 1.6, 0.0]}
  - {name: crate_4, urdf: ../models/crate.urdf, pose: [-1.62, 1.6, 0.0]}
  - {name: crate_5, urdf: ../models/crate.urdf, pose: [-1.2600000000000002, 1.6, 0.0]}
  - {name: crate_6, urdf: ../models/crate.urdf, pose: [-0.9000000000000004, 1.6, 0.0]}
  - {name: crate_7, urdf: ../models/crate.urdf, pose: [-0.54, 1.6, 0.0]}
  - {name: crate_8, urdf: ../models/crate.urdf, pose: [-0.18000000000000016, 1.6, 0.0]}
  - {name: crate_9, urdf: ../models/crate.urdf, pose: [0.17999999999999972, 1.6, 0.0]}
  - {name: crate_10, urdf: ../models/crate.urdf, pose: [0.5399999999999996, 1.6, 0.0]}
  - {name: crate_11, urdf: ../models/crate.urdf, pose: [0.8999999999999995, 1.6, 0.0]}
  - {name: crate_12, urdf: ../models/crate.urdf, pose: [1.2599999999999998, 1.6, 0.0]}
  - {name: crate_13, urdf: ../models/crate.urdf, pose: [1.62, 1.6, 0.0]}
  - {name: crate_14, urdf: ../models/crate.urdf, pose: [1.9799999999999995, 1.6, 0.0]}
  - {name: crate_15, urdf: ../models/crate.urdf, pose: [2.34, 1.6, 0.0]}
  - {name: wall_north, urdf: ../models/wall_long.urdf, pose: [0.0, 7.3, 0.0]}
  - {name: wall_south, urdf: ../models/wall_long.urdf, pose: [0.0, -2.1, 0.0]}
  - {name: wall_east, urdf: ../models/wall_storage.urdf, pose: [3.1, 2.6, 0.0]}
  - {name: wall_west, urdf: ../models/wall_storage.urdf, pose: [-3.1, 2.6, 0.0]}
