<?xml version="1.0"?>
<package format="3">
  <name>ontological_planner</name>
  <version>0.1.0</version>
  <description>
    Ontological physics-based motion planning for manipulation: OMPL control planners with ODE in
    the loop, guided by knowledge inferred by SWI-Prolog predicates over an OWL ontology served
    by a reasoner node (json_prolog compatible).
  </description>
  <maintainer email="maintainers@ontological-planner.org">ontological_planner maintainers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>

  <build_depend>message_generation</build_depend>
  <depend>roscpp</depend>
  <depend>roslib</depend>
  <depend>std_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>visualization_msgs</depend>
  <depend>tf2_ros</depend>
  <depend>swi-prolog</depend>
  <exec_depend>message_runtime</exec_depend>
  <exec_depend>rospy</exec_depend>

  <test_depend>rostest</test_depend>
  <test_depend>rosunit</test_depend>
  <test_depend>python3-rdflib</test_depend>
</package>
