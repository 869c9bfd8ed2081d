<?xml version="1.0"?>
<!-- The paper's 2-DOF spherical robot: a sphere moving in the plane (planar joint added by the physics). -->
<robot name="robot">
  <link name="robot">
    <inertial>
      <mass value="1.0"/>
      <inertia ixx="0.016" ixy="0" ixz="0" iyy="0.016" iyz="0" izz="0.016"/>
    </inertial>
    <visual><geometry><sphere radius="0.2"/></geometry></visual>
    <collision><geometry><sphere radius="0.2"/></geometry></collision>
  </link>
</robot>
