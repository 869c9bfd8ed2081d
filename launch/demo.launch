<launch>
  <!-- Demo: the reasoner on a scene, then ReadTheWorld + FormulateOntology printing what the predicates infer. -->
  <arg name="scene" default="paper_room" doc="scene under scenes/"/>
  <include file="$(find ontological_planner)/launch/reasoner.launch">
    <arg name="scene" value="$(arg scene)"/>
  </include>
  <node pkg="ontological_planner" type="formulate_ontology" name="formulate_ontology" output="screen" required="true">
    <param name="scene" value="$(find ontological_planner)/scenes/$(arg scene)/scene.yaml"/>
    <param name="reasoner" value="/reasoner"/>
  </node>
</launch>
