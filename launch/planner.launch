<launch>
  <!-- The smart motion planner: OMPL control planners with ODE in the loop, asking the reasoner for knowledge.
       Every name is relative: in a namespace (ROS_NAMESPACE, or a group ns), it asks that namespace's reasoner. -->
  <arg name="scene" default="paper_room" doc="scene planned when a request leaves it empty: a folder under scenes/ or a scene.yaml path"/>
  <arg name="reasoner" default="reasoner" doc="the reasoner node, relative to this namespace"/>
  <arg name="replay" default="true" doc="replay solutions in real time (TF frame per body, markers)"/>
  <node pkg="ontological_planner" type="planner_node" name="planner" output="screen" required="true">
    <param name="scenes_dir" value="$(find ontological_planner)/scenes"/>
    <param name="default_scene" value="$(arg scene)"/>
    <param name="reasoner" value="$(arg reasoner)"/>
    <param name="reasoner_wait" value="20.0"/>
    <param name="frame_id" value="map"/>
    <param name="replay" value="$(arg replay)"/>
    <rosparam file="$(find ontological_planner)/config/planner.yaml"/>
  </node>
</launch>
