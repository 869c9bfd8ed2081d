<launch>
  <!-- Demo: reasoner + planner on a scene; `rosrun ontological_planner plan` asks for a plan, rviz shows it. -->
  <arg name="scene" default="paper_room" doc="scene under scenes/"/>
  <arg name="scene_file" default="" doc="the path of your own scene.yaml (overrides scene)"/>
  <arg name="rviz" default="false" doc="open rviz with config/demo.rviz"/>
  <arg name="replay" default="true" doc="replay solutions in real time"/>
  <arg name="fixed_frame" default="$(eval (optenv('ROS_NAMESPACE', '').strip('/') + '/map').lstrip('/'))"
       doc="rviz's fixed frame: the planner's frames carry its namespace (robot1/map); give it in a group ns"/>
  <include file="$(find ontological_planner)/launch/reasoner.launch">
    <arg name="scene" value="$(arg scene)"/>
    <arg name="scene_file" value="$(arg scene_file)"/>
  </include>
  <include file="$(find ontological_planner)/launch/planner.launch">
    <arg name="scene" value="$(eval scene_file if scene_file else scene)"/>
    <arg name="replay" value="$(arg replay)"/>
  </include>
  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(find ontological_planner)/config/demo.rviz -f $(arg fixed_frame)"/>
</launch>
