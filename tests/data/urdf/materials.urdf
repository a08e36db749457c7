<?xml version="1.0"?>
<!-- Two boxes with the same red material: a glTF whose own material is blue-grey (it keeps it, as in
     RViz) and an STL, which has none (it takes the red). tests/cli/urdf_test.cpp renders it. -->
<robot name="materials">
  <material name="red"><color rgba="0.9 0.05 0.05 1"/></material>
  <link name="painted">
    <visual>
      <geometry><mesh filename="../meshes/box_y_up.gltf"/></geometry>
      <material name="red"/>
    </visual>
  </link>
  <link name="plain">
    <visual>
      <geometry><mesh filename="../meshes/box_ascii.stl"/></geometry>
      <material name="red"/>
    </visual>
  </link>
  <joint name="beside" type="fixed">
    <parent link="painted"/>
    <child link="plain"/>
    <origin xyz="2.5 0 0"/>
  </joint>
</robot>
