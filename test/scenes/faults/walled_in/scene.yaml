# Deliberately unsolvable (test_node_faults.py): the robot is walled in at the west end of a corridor, so every plan runs to its time limit.
# Made from scenes/corridor with one more wall, the blocker.
name: walled_in
ontology: walled_in.owl
bounds: {x: [-3.5, 3.5], y: [-1.2, 1.2]}
physics: {friction: 0.5, gravity: 9.81, step: 0.01, cfm: 1.0e-5, erp: 0.2}
goal: [1.9, 0.0]
bodies:
  - {name: robot, urdf: ../../../../scenes/models/robot.urdf, pose: [-2.2, 0.0, 0.0]}
  - {name: car, urdf: ../../../../scenes/models/car.urdf, pose: [1.9, 0.0, 0.0]}
  - {name: wall_north, urdf: ../../../../scenes/models/corridor_long.urdf, pose: [0.0, 0.9, 0.0]}
  - {name: wall_south, urdf: ../../../../scenes/models/corridor_long.urdf, pose: [0.0, -0.9, 0.0]}
  - {name: wall_east, urdf: ../../../../scenes/models/corridor_end.urdf, pose: [3.1, 0.0, 0.0]}
  - {name: wall_west, urdf: ../../../../scenes/models/corridor_end.urdf, pose: [-3.1, 0.0, 0.0]}
  - {name: blocker, urdf: ../../../../scenes/models/corridor_end.urdf, pose: [-1.5, 0.0, 0.0]}
