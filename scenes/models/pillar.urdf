<?xml version="1.0"?>
<!-- An anchored pillar, 0.3 m square. -->
<robot name="pillar">
  <link name="world"/>
  <joint name="pillar_anchor" type="fixed">
    <parent link="world"/>
    <child link="pillar"/>
  </joint>
  <link name="pillar">
    <inertial>
      <mass value="50.0"/>
      <inertia ixx="1.0" ixy="0" ixz="0" iyy="1.0" iyz="0" izz="1.0"/>
    </inertial>
    <visual><geometry><box size="0.3 0.3 0.8"/></geometry></visual>
    <collision><geometry><box size="0.3 0.3 0.8"/></geometry></collision>
  </link>
</robot>
