# rosdep data (REP 111) for the keys of package.xml that Debian's own rosdep data
# (/usr/share/python3-rosdep2/debian.yaml, ROS packages only) does not hold. The keys are rosdistro's
# (rosdep/base.yaml, rosdep/python.yaml), so `rosdep install --from-paths .` works where `rosdep update`
# can reach them; offline, add this file as a source:
#   echo "yaml file://$PWD/config/rosdep.yaml debian" | sudo tee /etc/ros/rosdep/sources.list.d/30-ontological-planner.list
# swi-prolog resolves to the package without the X11 front end (rosdistro: swi-prolog).
cmake: {debian: [cmake]}
pkg-config: {debian: [pkg-config]}
python3-catkin-pkg: {debian: [python3-catkin-pkg]}
eigen: {debian: [libeigen3-dev]}
yaml-cpp: {debian: [libyaml-cpp-dev]}
libboost-serialization-dev: {debian: [libboost-serialization-dev]}
libboost-filesystem-dev: {debian: [libboost-filesystem-dev]}
libboost-system-dev: {debian: [libboost-system-dev]}
opende: {debian: [libode-dev]}
swi-prolog: {debian: [swi-prolog-nox]}
python3-matplotlib: {debian: [python3-matplotlib]}
python3-rdflib: {debian: [python3-rdflib]}
xvfb: {debian: [xvfb]}
python3-pil: {debian: [python3-pil]}
