# Parameters of the control planners (all five: KPIECE1, RRT, PDST, SST, EST).
goal_bias: 0.05          # probability of expanding towards the goal
heading_bias: 0.6        # with knowledge: probability that a control follows the guidance (push region, push, goal)
propagation_step: 0.05   # s per propagation step (a multiple of the scene's physics step)
min_control_steps: 1     # shortest control duration, in propagation steps
max_control_steps: 20    # longest control duration, in propagation steps
projection_cell: 0.25    # m, cell of the projection (robot position; with knowledge also the push) for KPIECE1, PDST, EST
