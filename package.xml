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

  <!-- Every dependency by its rosdep key. Keys of ROS packages resolve through Debian's own rosdep data
       (/usr/share/python3-rosdep2/debian.yaml); the others are rosdistro's base.yaml/python.yaml keys, and
       config/rosdep.yaml resolves them on Debian 12 for a machine that cannot run `rosdep update`.
       test/test_dependencies.py checks that these keys and config/debian-packages.txt agree. -->
  <buildtool_depend>catkin</buildtool_depend>
  <buildtool_depend>cmake</buildtool_depend>
  <buildtool_depend>pkg-config</buildtool_depend>
  <buildtool_depend>python3-catkin-pkg</buildtool_depend>

  <build_depend>message_generation</build_depend>
  <build_depend>eigen</build_depend>
  <build_depend>yaml-cpp</build_depend>
  <build_depend>urdfdom</build_depend>
  <build_depend>libboost-serialization-dev</build_depend>
  <build_depend>libboost-filesystem-dev</build_depend>
  <build_depend>libboost-system-dev</build_depend>

  <depend>roscpp</depend>
  <depend>roslib</depend>
  <depend>std_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>visualization_msgs</depend>
  <depend>tf2_ros</depend>
  <depend>tf2_msgs</depend>
  <depend>actionlib</depend>
  <depend>actionlib_msgs</depend>
  <depend>ompl</depend>
  <depend>opende</depend>
  <depend>swi-prolog</depend>

  <exec_depend>message_runtime</exec_depend>
  <exec_depend>rospy</exec_depend>
  <exec_depend>roslaunch</exec_depend>
  <exec_depend>rosout</exec_depend>
  <exec_depend>rosbash</exec_depend>
  <exec_depend>rospack</exec_depend>
  <exec_depend>rosparam</exec_depend>
  <exec_depend>rosservice</exec_depend>
  <exec_depend>rostopic</exec_depend>
  <exec_depend>rosnode</exec_depend>
  <exec_depend>rviz</exec_depend>
  <exec_depend>python3-matplotlib</exec_depend>
  <exec_depend>xvfb</exec_depend>
  <exec_depend>python3-pil</exec_depend>

  <test_depend>rostest</test_depend>
  <test_depend>rosunit</test_depend>
  <test_depend>python3-rdflib</test_depend>
</package>
