<?xml version="1.0"?>
<!-- The car-like body: a 1.0 x 0.5 x 0.4 m box; its wheel drive is semantics, in paper_room.owl. -->
<robot name="car">
  <link name="car">
    
      
      
    
    <visual><geometry><box size="1.0 0.5 0.4"/></geometry></visual>
    <collision><geometry><box size="1.0 0.5 0.4"/></geometry></collision>
  </link>
</robot>
