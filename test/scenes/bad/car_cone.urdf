<?xml version="1.0"?>
<!-- The car-like body: a 1.0 x 0.5 x 0.4 m box; its wheel drive is semantics, in paper_room.owl. -->
<robot name="car">
  <link name="car">
    <inertial>
      <mass value="2.0"/>
      <inertia ixx="0.0683" ixy="0" ixz="0" iyy="0.1933" iyz="0" izz="0.2083"/>
    </inertial>
    <visual><geometry><cone radius="0.3" length="0.4"/></geometry></visual>
    <collision><geometry><cone radius="0.3" length="0.4"/></geometry></collision>
  </link>
</robot>
