<launch>
  <!-- The knowledge-based reasoning engine: OWL TBox + a scene ABox, Prolog modules of reasoner/.
       The query server's options keep their defaults (reasoner/query_server.pl, option_default/3)
       unless an argument below is given. -->
  <arg name="scene" default="paper_room" doc="scene under scenes/ whose OWL individuals and initial world are loaded"/>
  <arg name="scene_file" default="" doc="the path of your own scene.yaml (overrides scene)"/>
  <arg name="name" default="reasoner" doc="the node's name: json_prolog makes it a drop-in for KnowRob's clients"/>
  <arg name="query_time_limit" default="" doc="seconds a query (or one incremental solution) may take"/>
  <arg name="idle_timeout" default="" doc="seconds after which an unused open query is finished"/>
  <arg name="max_open_queries" default="" doc="incremental queries open at once"/>
  <arg name="max_solutions" default="" doc="solutions an ALL query may have"/>
  <arg name="max_query_memory" default="" doc="bytes of stack all query engines share"/>
  <node pkg="ontological_planner" type="reasoner_node" name="$(arg name)" output="screen" required="true">
    <param name="module_dir" value="$(find ontological_planner)/reasoner"/>
    <rosparam param="tbox_files" subst_value="true">["$(find ontological_planner)/owl/manipulation.owl"]</rosparam>
    <param name="scene" value="$(eval scene_file if scene_file else find('ontological_planner') + '/scenes/' + scene + '/scene.yaml')"/>
    <param if="$(eval query_time_limit != '')" name="query_time_limit" value="$(arg query_time_limit)" type="double"/>
    <param if="$(eval idle_timeout != '')" name="idle_timeout" value="$(arg idle_timeout)" type="double"/>
    <param if="$(eval max_open_queries != '')" name="max_open_queries" value="$(arg max_open_queries)" type="int"/>
    <param if="$(eval max_solutions != '')" name="max_solutions" value="$(arg max_solutions)" type="int"/>
    <param if="$(eval max_query_memory != '')" name="max_query_memory" value="$(arg max_query_memory)" type="int"/>
  </node>
</launch>
