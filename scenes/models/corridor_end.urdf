<?xml version="1.0"?>
<!-- A corridor end wall. -->
<robot name="corridor_end">
  <link name="world"/>
  <joint name="corridor_end_anchor" type="fixed">
    <parent link="world"/>
    <child link="corridor_end"/>
  </joint>
  <link name="corridor_end">
    <inertial>
      <mass value="50.0"/>
      <inertia ixx="1.0" ixy="0" ixz="0" iyy="1.0" iyz="0" izz="1.0"/>
    </inertial>
    <visual><geometry><box size="0.2 2.0 0.6"/></geometry></visual>
    <collision><geometry><box size="0.2 2.0 0.6"/></geometry></collision>
  </link>
</robot>
