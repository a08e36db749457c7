<?xml version="1.0"?>
<robot name="bad">
  <link name="base">
    <visual>
      <geometry><capsule radius="0.1" length="0.2"/></geometry>
    </visual>
  </link>
</robot>
