# One manipulation of a re-simulated solution: a body that moved, from where the robot acted, and why it could.
string body
string element         # the region of body the robot was in when the body began to move ("" when another body shoved it)
string action          # push
float64 t_start        # s from the start of the solution
float64 t_end
float64 displacement   # m, between the body's poses at t_start and t_end
string reason          # e.g. "valid_region(car, car_front, true); push 'car' from car_front (0.85 m to clear the goal)",
                       #   "no knowledge" in the baseline
