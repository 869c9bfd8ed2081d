<?xml version="1.0"?>
<!-- A room wall (6.4 x 0.2 x 0.6 m), anchored to the world by a fixed joint. -->
<robot name="wall_long">
  <link name="world"/>
  <joint name="wall_long_anchor" type="fixed">
    <parent link="world"/>
    <child link="wall_long"/>
  </joint>
  <link name="wall_long">
    <inertial>
      <mass value="50.0"/>
      <inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/>
    </inertial>
    <visual><geometry><box size="6.4 0.2 0.6"/></geometry></visual>
    <collision><geometry><box size="6.4 0.2 0.6"/></geometry></collision>
  </link>
</robot>
