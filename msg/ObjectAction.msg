# One answer of action_type(Obj, ObjElement, Action).
string object          # scene object name
string element         # element (part) of the object
string action          # "push", "pick" or "place"
