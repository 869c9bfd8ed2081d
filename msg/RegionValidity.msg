# One answer of valid_region(Obj, ObjElement, ValidRegion).
string object          # scene object name
string element         # pushable element whose manipulation region is meant
bool valid             # true when no other body (the robot aside) overlaps the region
