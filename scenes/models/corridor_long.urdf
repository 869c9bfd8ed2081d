<?xml version="1.0"?>
<!-- A corridor wall. -->
<robot name="corridor_long">
  <link name="world"/>
  <joint name="corridor_long_anchor" type="fixed">
    <parent link="world"/>
    <child link="corridor_long"/>
  </joint>
  <link name="corridor_long">
    <inertial>
      <mass value="50.0"/>
      <inertia ixx="1.0" ixy="0" ixz="0" iyy="1.0" iyz="0" izz="1.0"/>
    </inertial>
    <visual><geometry><box size="6.4 0.2 0.6"/></geometry></visual>
    <collision><geometry><box size="6.4 0.2 0.6"/></geometry></collision>
  </link>
</robot>
