<?xml version="1.0"?>
<robot name="bad">
  <link name="base">
    <visual>
      <origin xyz="0 0 0.1"/>
    </visual>
  </link>
</robot>
