# One answer of effective_class(Obj, Class, Reason): the class an object has at the current world.
string object           # scene object name
string effective_class  # fixed, free or constrained (rule 5: a constrained object without a valid region is fixed)
string reason           # predefined, anchored, too_heavy, no_action or no_valid_region for fixed objects; none otherwise
