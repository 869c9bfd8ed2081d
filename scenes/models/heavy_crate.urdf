<?xml version="1.0"?>
<!-- A heavy crate, 0.4 m cube, 10 kg: 49.05 N of friction at mu 0.5. -->
<robot name="heavy_crate">
  <link name="heavy_crate">
    <inertial>
      <mass value="10.0"/>
      <inertia ixx="0.27" ixy="0" ixz="0" iyy="0.27" iyz="0" izz="0.27"/>
    </inertial>
    <visual><geometry><box size="0.4 0.4 0.4"/></geometry></visual>
    <collision><geometry><box size="0.4 0.4 0.4"/></geometry></collision>
  </link>
</robot>
