<?xml version="1.0"?>
<robot name="bad">
  <link name="base">
    <collision>
      <geometry><mesh/></geometry>
    </collision>
    <visual>
      <geometry><mesh/></geometry>
    </visual>
  </link>
</robot>
