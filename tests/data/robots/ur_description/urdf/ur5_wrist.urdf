<?xml version="1.0"?>
<!-- The UR5 wrist alone: wrist_1_link, wrist_2_link and wrist_3_link of ur5.urdf (its links and two
     joints copied unchanged, BSD as the rest of ur_description): a close-up of real CAD meshes
     for the golden tests (their sub-millimetre triangles; their own Collada materials). -->
<robot name="ur5_wrist">
  <link name="wrist_1_link">
    <visual>
      <origin xyz="0 0 -0.093" rpy="1.5707963267948966 0 0" />
      <geometry>
        <mesh filename="package://ur_description/meshes/ur5/visual/wrist1.dae" />
      </geometry>
      <material name="LightGrey">
        <color rgba="0.7 0.7 0.7 1.0" />
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.093" rpy="1.5707963267948966 0 0" />
      <geometry>
        <mesh filename="package://ur_description/meshes/ur5/collision/wrist1.stl" />
      </geometry>
    </collision>
  </link>
  <link name="wrist_2_link">
    <visual>
      <origin xyz="0 0 -0.095" rpy="0 0 0" />
      <geometry>
        <mesh filename="package://ur_description/meshes/ur5/visual/wrist2.dae" />
      </geometry>
      <material name="LightGrey">
        <color rgba="0.7 0.7 0.7 1.0" />
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.095" rpy="0 0 0" />
      <geometry>
        <mesh filename="package://ur_description/meshes/ur5/collision/wrist2.stl" />
      </geometry>
    </collision>
  </link>
  <link name="wrist_3_link">
    <visual>
      <origin xyz="0 0 -0.0818" rpy="1.5707963267948966 0 0" />
      <geometry>
        <mesh filename="package://ur_description/meshes/ur5/visual/wrist3.dae" />
      </geometry>
      <material name="LightGrey">
        <color rgba="0.7 0.7 0.7 1.0" />
      </material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.0818" rpy="1.5707963267948966 0 0" />
      <geometry>
        <mesh filename="package://ur_description/meshes/ur5/collision/wrist3.stl" />
      </geometry>
    </collision>
  </link>
  <joint name="wrist_2_joint" type="revolute">
    <parent link="wrist_1_link" />
    <child link="wrist_2_link" />
    <origin xyz="0 -0.09465 -1.941303950897609e-11" rpy="1.570796327 0 0" />
    <axis xyz="0 0 1" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="28.0" velocity="3.141592653589793" />
    <dynamics damping="0" friction="0" />
  </joint>
  <joint name="wrist_3_joint" type="revolute">
    <parent link="wrist_2_link" />
    <child link="wrist_3_link" />
    <origin xyz="0 0.0823 -1.688001216681175e-11" rpy="1.570796326589793 3.141592653589793 3.141592653589793" />
    <axis xyz="0 0 1" />
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="28.0" velocity="3.141592653589793" />
    <dynamics damping="0" friction="0" />
  </joint>
</robot>
