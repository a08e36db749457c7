<?xml version="1.0"?>
<!-- A small legged figure written for articula's tests: a body with four legs (hip and knee
     each), a continuous neck, a fixed mast, a prismatic tail, two mimic knees (one following
     the other: a chain), boxes, cylinders, spheres, a relative mesh with a scale, robot-level
     and inline materials. Links are declared children first, so the reader must reorder. -->
<robot name="legged">
  <material name="body_blue"><color rgba="0.2 0.3 0.8 1"/></material>
  <material name="leg_grey"><color rgba="0.6 0.6 0.6 1"/></material>
  <link name="shin_lf">
    <visual><origin xyz="0 0 -0.1"/><geometry><cylinder radius="0.02" length="0.2"/></geometry><material name="leg_grey"/></visual>
    <visual><origin xyz="0 0 -0.2" rpy="0 0 0.3"/><geometry><mesh filename="meshes/foot.stl" scale="0.04 0.03 0.02"/></geometry></visual>
    <collision><origin xyz="0 0 -0.1"/><geometry><cylinder radius="0.025" length="0.2"/></geometry></collision>
  </link>
  <link name="thigh_lf">
    <visual><origin xyz="0 0 -0.1"/><geometry><box size="0.04 0.04 0.2"/></geometry><material name="leg_grey"/></visual>
    <collision><origin xyz="0 0 -0.1"/><geometry><box size="0.05 0.05 0.2"/></geometry></collision>
  </link>
  <link name="shin_rf">
    <visual><origin xyz="0 0 -0.1"/><geometry><cylinder radius="0.02" length="0.2"/></geometry><material name="leg_grey"/></visual>
    <visual><origin xyz="0 0 -0.2" rpy="0 0 0.3"/><geometry><mesh filename="meshes/foot.stl" scale="0.04 0.03 0.02"/></geometry></visual>
    <collision><origin xyz="0 0 -0.1"/><geometry><cylinder radius="0.025" length="0.2"/></geometry></collision>
  </link>
  <link name="thigh_rf">
    <visual><origin xyz="0 0 -0.1"/><geometry><box size="0.04 0.04 0.2"/></geometry><material name="leg_grey"/></visual>
    <collision><origin xyz="0 0 -0.1"/><geometry><box size="0.05 0.05 0.2"/></geometry></collision>
  </link>
  <link name="shin_lr">
    <visual><origin xyz="0 0 -0.1"/><geometry><cylinder radius="0.02" length="0.2"/></geometry><material name="leg_grey"/></visual>
    <visual><origin xyz="0 0 -0.2" rpy="0 0 0.3"/><geometry><mesh filename="meshes/foot.stl" scale="0.04 0.03 0.02"/></geometry></visual>
    <collision><origin xyz="0 0 -0.1"/><geometry><cylinder radius="0.025" length="0.2"/></geometry></collision>
  </link>
  <link name="thigh_lr">
    <visual><origin xyz="0 0 -0.1"/><geometry><box size="0.04 0.04 0.2"/></geometry><material name="leg_grey"/></visual>
    <collision><origin xyz="0 0 -0.1"/><geometry><box size="0.05 0.05 0.2"/></geometry></collision>
  </link>
  <link name="shin_rr">
    <visual><origin xyz="0 0 -0.1"/><geometry><cylinder radius="0.02" length="0.2"/></geometry><material name="leg_grey"/></visual>
    <visual><origin xyz="0 0 -0.2" rpy="0 0 0.3"/><geometry><mesh filename="meshes/foot.stl" scale="0.04 0.03 0.02"/></geometry></visual>
    <collision><origin xyz="0 0 -0.1"/><geometry><cylinder radius="0.025" length="0.2"/></geometry></collision>
  </link>
  <link name="thigh_rr">
    <visual><origin xyz="0 0 -0.1"/><geometry><box size="0.04 0.04 0.2"/></geometry><material name="leg_grey"/></visual>
    <collision><origin xyz="0 0 -0.1"/><geometry><box size="0.05 0.05 0.2"/></geometry></collision>
  </link>
  <link name="body">
    <inertial><mass value="5"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial>
    <visual><geometry><box size="0.6 0.3 0.1"/></geometry><material name="body_blue"/></visual>
    <visual><origin xyz="0.3 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.05" length="0.02"/></geometry><material name="nose_red"><color rgba="0.9 0.1 0.1 1"/></material></visual>
    <collision><geometry><box size="0.6 0.3 0.1"/></geometry></collision>
  </link>
  <link name="head">
    <visual><origin xyz="0.05 0 0.05"/><geometry><sphere radius="0.07"/></geometry><material name="nose_red"/></visual>
    <collision><origin xyz="0.05 0 0.05"/><geometry><sphere radius="0.07"/></geometry></collision>
  </link>
  <link name="mast">
    <visual><origin xyz="0 0 0.05"/><geometry><cylinder radius="0.005" length="0.1"/></geometry></visual>
  </link>
  <link name="tail">
    <visual><origin xyz="-0.05 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.01" length="0.1"/></geometry><material name="body_blue"/></visual>
  </link>
  <joint name="neck" type="continuous">
    <parent link="body"/><child link="head"/>
    <origin xyz="0.3 0 0.1" rpy="0 -0.2 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="mast_mount" type="fixed">
    <parent link="head"/><child link="mast"/>
    <origin xyz="0.02 0 0.12" rpy="0.1 0.2 0.3"/>
  </joint>
  <joint name="tail_slide" type="prismatic">
    <parent link="body"/><child link="tail"/>
    <origin xyz="-0.3 0 0.02" rpy="0 0.4 3.141592653589793"/>
    <axis xyz="-1 0 0"/>
    <limit lower="0" upper="0.08" effort="10" velocity="0.5"/>
  </joint>
  <joint name="hip_lf" type="revolute">
    <parent link="body"/><child link="thigh_lf"/>
    <origin xyz="0.25 0.15 -0.05" rpy="0.05 0 0"/>
    <axis xyz="0 0.7071 0.7071"/>
    <limit lower="-0.8" upper="0.8" effort="20" velocity="3"/>
    <dynamics damping="0.1"/>
  </joint>
  <joint name="knee_lf" type="revolute">
    <parent link="thigh_lf"/><child link="shin_lf"/>
    <origin xyz="0 0 -0.2"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.5" upper="0.2" effort="20" velocity="3"/>
  </joint>
  <joint name="hip_rf" type="revolute">
    <parent link="body"/><child link="thigh_rf"/>
    <origin xyz="0.25 -0.15 -0.05" rpy="-0.05 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.8" upper="0.8" effort="20" velocity="3"/>
    <dynamics damping="0.1"/>
  </joint>
  <joint name="knee_rf" type="revolute">
    <parent link="thigh_rf"/><child link="shin_rf"/>
    <origin xyz="0 0 -0.2"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.5" upper="0.2" effort="20" velocity="3"/>
  </joint>
  <joint name="hip_lr" type="revolute">
    <parent link="body"/><child link="thigh_lr"/>
    <origin xyz="-0.25 0.15 -0.05" rpy="0.05 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.8" upper="0.8" effort="20" velocity="3"/>
    <dynamics damping="0.1"/>
  </joint>
  <joint name="knee_lr" type="revolute">
    <parent link="thigh_lr"/><child link="shin_lr"/>
    <origin xyz="0 0 -0.2"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.5" upper="0.2" effort="20" velocity="3"/>
    <mimic joint="knee_rr" multiplier="2"/>
  </joint>
  <joint name="hip_rr" type="revolute">
    <parent link="body"/><child link="thigh_rr"/>
    <origin xyz="-0.25 -0.15 -0.05" rpy="-0.05 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.8" upper="0.8" effort="20" velocity="3"/>
    <dynamics damping="0.1"/>
  </joint>
  <joint name="knee_rr" type="revolute">
    <parent link="thigh_rr"/><child link="shin_rr"/>
    <origin xyz="0 0 -0.2"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.5" upper="0.2" effort="20" velocity="3"/>
    <mimic joint="knee_lf" multiplier="-0.5" offset="0.1"/>
  </joint>
  <transmission name="hip_lf_transmission"><type>transmission_interface/SimpleTransmission</type></transmission>
  <gazebo reference="body"><material>Gazebo/Blue</material></gazebo>
</robot>
