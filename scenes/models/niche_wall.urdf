<?xml version="1.0"?>
<!-- A side wall of a niche (1.4 x 0.2 x 0.6 m). -->
<robot name="niche_wall">
  <link name="world"/>
  <joint name="niche_wall_anchor" type="fixed">
    <parent link="world"/>
    <child link="niche_wall"/>
  </joint>
  <link name="niche_wall">
    <inertial>
      <mass value="50.0"/>
      <inertia ixx="1.0" ixy="0" ixz="0" iyy="1.0" iyz="0" izz="1.0"/>
    </inertial>
    <visual><geometry><box size="1.4 0.2 0.6"/></geometry></visual>
    <collision><geometry><box size="1.4 0.2 0.6"/></geometry></collision>
  </link>
</robot>
