<?xml version="1.0"?>
<robot name="bad">
  <link name="base">
    <visual>
      <geometry><cylinder radius="0.1"/></geometry>
    </visual>
  </link>
</robot>
