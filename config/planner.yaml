# Overrides of the planner node's parameters (launch/planner.launch loads this file). Empty: every default of
# core::PlannerParameters (planning_setup.h, the one place of the defaults) holds. The keys:
#   goal_bias          probability of expanding towards the goal (all five planners)
#   heading_bias       with knowledge: probability that a control sampled from a state (all five planners)
#                      heads as the guidance says (push region, push, grasp, place, goal)
#   heading_spread     rad, largest deviation of a guided control from the heading
#   propagation_step   s per propagation step (a multiple of the scene's physics step)
#   min_control_steps  shortest control duration, in propagation steps
#   max_control_steps  longest control duration, in propagation steps
#   projection_cell    m, cell of the projection (robot position; with knowledge also the push) for KPIECE1, PDST, EST
#   threads            threads of a request, each with its own ODE world; 1 (the default): same seed, same
#                      tree. More: as parallel_mode says
#   parallel_mode      how more threads plan: one_tree (any planner): one tree whose expansions the threads
#                      propagate at once, same seed and threads, same tree (RRT, SST, PDST and EST without
#                      knowledge: the tree of one thread, whatever the threads; SST with knowledge: the same
#                      tree for any number above one); race: instances with seeds seed,
#                      seed + 1, ... race, the first exact, re-simulated solution wins and the response names its
#                      seed (threads=1 with that seed gives the same answer again); auto (the default): one_tree
#                      but for PDST with knowledge, which races (the faster for each on the benchmark)
#   ompl_parameters    OMPL parameters of the planner by name, e.g. {range: "0.5"} (a request may add more)
{}
