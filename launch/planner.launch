<launch>
  <!-- The smart motion planner: OMPL control planners with ODE in the loop, asking /reasoner for knowledge. -->
  <arg name="scene" default="paper_room" doc="scene planned when a request leaves it empty"/>
  <arg name="replay" default="true" doc="replay solutions in real time (TF frame per body, markers)"/>
  <node pkg="ontological_planner" type="planner_node" name="planner" output="screen" required="true">
    <param name="scenes_dir" value="$(find ontological_planner)/scenes"/>
    <param name="default_scene" value="$(arg scene)"/>
    <param name="reasoner" value="/reasoner"/>
    <param name="reasoner_wait" value="20.0"/>
    <param name="frame_id" value="map"/>
    <param name="replay" value="$(arg replay)"/>
    <rosparam file="$(find ontological_planner)/config/planner.yaml"/>
  </node>
</launch>
