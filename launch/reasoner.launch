<launch>
  <!-- The knowledge-based reasoning engine: OWL TBox + a scene ABox, Prolog modules of reasoner/. -->
  <arg name="scene" default="paper_room" doc="scene under scenes/ whose OWL individuals are loaded"/>
  <arg name="query_time_limit" default="1.0" doc="seconds a query (or one incremental solution) may take"/>
  <arg name="idle_timeout" default="60.0" doc="seconds after which an unused open query is finished"/>
  <node pkg="ontological_planner" type="reasoner_node" name="reasoner" output="screen" required="true">
    <param name="module_dir" value="$(find ontological_planner)/reasoner"/>
    <rosparam param="tbox_files" subst_value="true">["$(find ontological_planner)/owl/manipulation.owl"]</rosparam>
    <param name="scene_owl" value="$(find ontological_planner)/scenes/$(arg scene)/$(arg scene).owl"/>
    <param name="query_time_limit" value="$(arg query_time_limit)"/>
    <param name="idle_timeout" value="$(arg idle_timeout)"/>
    <param name="max_open_queries" value="256"/>
    <param name="max_solutions" value="100000"/>
  </node>
</launch>
