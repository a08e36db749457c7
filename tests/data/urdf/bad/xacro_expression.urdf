<?xml version="1.0"?>
<robot name="bad" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <link name="base">
    <visual>
      <geometry><box size="${length} 0.1 0.1"/></geometry>
    </visual>
  </link>
</robot>
