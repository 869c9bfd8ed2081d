# A crate on the goal at the end of a dead-end niche, as wide as the crate and a hand: pushed, it only goes deeper; the robot must carry it out (pick, place) to reach the goal.
# Written by scripts/make_scenes; geometry and inertia are in ../models.
name: niche
ontology: niche.owl
bounds: {x: [-3.5, 3.5], y: [-2.5, 2.5]}
physics: {friction: 0.5, gravity: 9.81, step: 0.01, cfm: 1.0e-5, erp: 0.2}
goal: [2.7, 0.6]
bodies:
  - {name: robot, urdf: ../models/robot.urdf, pose: [-2.2, -1.2, 0.0]}
  - {name: car, urdf: ../models/car.urdf, pose: [-0.5, 1.4, 0.0]}
  - {name: crate_1, urdf: ../models/crate.urdf, pose: [2.8, 0.6, 0.0]}
  - {name: wall_north, urdf: ../models/wall_long.urdf, pose: [0.0, 2.1, 0.0]}
  - {name: wall_south, urdf: ../models/wall_long.urdf, pose: [0.0, -2.1, 0.0]}
  - {name: wall_east, urdf: ../models/wall_short.urdf, pose: [3.1, 0.0, 0.0]}
  - {name: wall_west, urdf: ../models/wall_short.urdf, pose: [-3.1, 0.0, 0.0]}
  - {name: niche_north, urdf: ../models/niche_wall.urdf, pose: [2.3, 1.03, 0.0]}
  - {name: niche_south, urdf: ../models/niche_wall.urdf, pose: [2.3, 0.17, 0.0]}
