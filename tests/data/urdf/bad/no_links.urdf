<?xml version="1.0"?>
<robot name="bad">
  <material name="grey"><color rgba="0.5 0.5 0.5 1"/></material>
</robot>
