# One answer of object_classification(Obj, ObjType, ManipType).
string object          # scene object name
string object_type     # "fixed" or "manipulatable"
string manip_type      # "none" (fixed), "free" or "constrained"
