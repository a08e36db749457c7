<?xml version="1.0"?>
<robot name="bad">
  <link name="world"/>
  <link name="base"/>
  <joint name="float" type="floating">
    <parent link="world"/>
    <child link="base"/>
  </joint>
</robot>
