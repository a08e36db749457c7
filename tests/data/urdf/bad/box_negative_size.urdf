<?xml version="1.0"?>
<robot name="bad">
  <link name="base">
    <visual>
      <geometry><box size="0.1 -0.1 0.1"/></geometry>
    </visual>
  </link>
</robot>
