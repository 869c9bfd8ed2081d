# One step of clearing_plan(Steps, Cost): push object from element along (dx, dy) by at least distance.
string object
string element          # the region the robot pushes from
float64 dx              # push direction in the world frame (unit)
float64 dy
float64 distance        # m, at least
string purpose          # in words: "to clear the goal", "to clear car_front of 'car'", "out of the way of ..."
bool target_is_goal     # the step frees the goal; otherwise object must leave the box below
float64 cx              # the world box object must leave: centre, yaw, half extents (m, rad)
float64 cy
float64 yaw
float64 hx
float64 hy
float64 cost            # m: the robot's approach plus the push
