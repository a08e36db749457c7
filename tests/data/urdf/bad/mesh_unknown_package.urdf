<?xml version="1.0"?>
<robot name="bad">
  <link name="base">
    <visual>
      <geometry><mesh filename="package://my_robot_description/meshes/base.stl"/></geometry>
    </visual>
  </link>
</robot>
