<?xml version="1.0"?>
<robot name="bad">
  <link name="base">
    <visual>
      <geometry><box size="0.1 0.1 0.1"/></geometry>
      <material name="hot"><color rgba="1.5 0 0 1"/></material>
    </visual>
  </link>
</robot>
