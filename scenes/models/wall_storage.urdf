<?xml version="1.0"?>
<!-- The scaling family's side wall (0.2 x 9.8 x 0.6 m). -->
<robot name="wall_storage">
  <link name="world"/>
  <joint name="wall_storage_anchor" type="fixed">
    <parent link="world"/>
    <child link="wall_storage"/>
  </joint>
  <link name="wall_storage">
    <inertial>
      <mass value="50.0"/>
      <inertia ixx="1.0" ixy="0" ixz="0" iyy="1.0" iyz="0" izz="1.0"/>
    </inertial>
    <visual><geometry><box size="0.2 9.8 0.6"/></geometry></visual>
    <collision><geometry><box size="0.2 9.8 0.6"/></geometry></collision>
  </link>
</robot>
