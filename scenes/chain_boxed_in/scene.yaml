# Infeasible: chain_1 with the cart itself boxed in: an anchored pillar in each of the cart's manipulation regions, so the cart can never leave the car's front region, and pushed from the rear the car runs into the pillar ahead.
# Written by scripts/make_scenes; geometry and inertia are in ../models.
name: chain_boxed_in
ontology: chain_boxed_in.owl
bounds: {x: [-3.5, 3.5], y: [-2.5, 2.5]}
physics: {friction: 0.5, gravity: 9.81, step: 0.01, cfm: 1.0e-5, erp: 0.2}
goal: [1.2, 0.6]
bodies:
  - {name: robot, urdf: ../models/robot.urdf, pose: [-2.2, -1.2, 0.0]}
  - {name: car, urdf: ../models/car.urdf, pose: [1.2, 0.6, 0.0]}
  - {name: cart_1, urdf: ../models/car.urdf, pose: [1.95, 0.6, 1.5707963267948966]}
  - {name: pillar_1, urdf: ../models/pillar.urdf, pose: [2.45, 0.6, 0.0]}
  - {name: pillar_2, urdf: ../models/pillar.urdf, pose: [1.95, 1.35, 0.0]}
  - {name: pillar_3, urdf: ../models/pillar.urdf, pose: [1.95, -0.15, 0.0]}
  - {name: wall_north, urdf: ../models/wall_long.urdf, pose: [0.0, 2.1, 0.0]}
  - {name: wall_south, urdf: ../models/wall_long.urdf, pose: [0.0, -2.1, 0.0]}
  - {name: wall_east, urdf: ../models/wall_short.urdf, pose: [3.1, 0.0, 0.0]}
  - {name: wall_west, urdf: ../models/wall_short.urdf, pose: [-3.1, 0.0, 0.0]}
