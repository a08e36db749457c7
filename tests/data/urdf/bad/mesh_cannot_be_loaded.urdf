<?xml version="1.0"?>
<robot name="bad">
  <link name="base">
    <visual>
      <geometry><mesh filename="meshes/truncated.stl"/></geometry>
    </visual>
  </link>
</robot>
