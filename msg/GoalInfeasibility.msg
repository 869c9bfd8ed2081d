# One answer of goal_infeasible(Obj, Reason): an object on the goal region that can never be moved off it.
string object          # the occupier
string reason          # the Prolog term, e.g. fixed(too_heavy(49.05,30.0)) or stuck([blocked(car_front,pillar_1),...])
string explanation     # in words, e.g. "goal occupied by 'heavy': fixed (too heavy: 49.1 N of friction > maxPushForce 30.0 N)"
