<?xml version="1.0"?>
<robot name="bad">
  <link name="base">
    <visual>
      <geometry><box size="0.1 0.1 0.1"/></geometry>
      <material name="gery"/>
    </visual>
  </link>
  <material name="grey"><color rgba="0.5 0.5 0.5 1"/></material>
</robot>
