<?xml version="1.0"?>
<!-- UR5-class 6-DoF arm, written for Nullspace Studio from the published UR5 DH parameters
     (d1 0.089159, a2 -0.425, a3 -0.39225, d4 0.10915, d5 0.09465, d6 0.0823; alpha pi/2 0 0 pi/2 -pi/2 0).
     Link frames are the DH frames before each fixed part: "base" is the controller (DH 0) frame, "tool0" is DH frame 6;
     "base_link" is turned pi about z as in the ROS description. Visuals: meshes/ (joint housings, tapered links, caps;
     written by ../make-link-meshes.py, in the DH plane like the collisions); collisions: cylinders along the links. -->
<robot name="ur5">
  <material name="blue"><color rgba="0.35 0.55 0.8 1"/></material>
  <material name="silver"><color rgba="0.78 0.79 0.81 1"/></material>
  <link name="base">
    <visual><geometry><mesh filename="meshes/base.stl"/></geometry><material name="silver"/></visual>
    <visual><geometry><mesh filename="meshes/base_trim.stl"/></geometry><material name="blue"/></visual>
    <collision><origin xyz="0 0 0.03" rpy="0 0 0"/><geometry><cylinder radius="0.075" length="0.06"/></geometry></collision>
  </link>
  <link name="base_link"/>
  <joint name="base_link-base_fixed_joint" type="fixed"><parent link="base"/><child link="base_link"/><origin xyz="0 0 0" rpy="0 0 3.14159265359"/></joint>
  <joint name="shoulder_pan_joint" type="revolute"><parent link="base"/><child link="shoulder_link"/><origin xyz="0 0 0" rpy="0 0 0"/><axis xyz="0 0 1"/><limit lower="-6.28318531" upper="6.28318531" effort="150" velocity="3.14159"/></joint>
  <link name="shoulder_link">
    <visual><geometry><mesh filename="meshes/shoulder_link.stl"/></geometry><material name="silver"/></visual>
    <collision><origin xyz="0 0 0.0445795" rpy="0 0 0"/><geometry><cylinder radius="0.055" length="0.089159"/></geometry></collision>
  </link>
  <joint name="shoulder_lift_joint" type="revolute"><parent link="shoulder_link"/><child link="upper_arm_link"/><origin xyz="0 0 0.089159" rpy="1.57079633 0 0"/><axis xyz="0 0 1"/><limit lower="-6.28318531" upper="6.28318531" effort="150" velocity="3.14159"/></joint>
  <link name="upper_arm_link">
    <visual><geometry><mesh filename="meshes/upper_arm_link.stl"/></geometry><material name="silver"/></visual>
    <visual><geometry><mesh filename="meshes/upper_arm_link_trim.stl"/></geometry><material name="blue"/></visual>
    <collision><origin xyz="-0.2125 0 0" rpy="0 -1.57079633 0"/><geometry><cylinder radius="0.055" length="0.425"/></geometry></collision>
  </link>
  <joint name="elbow_joint" type="revolute"><parent link="upper_arm_link"/><child link="forearm_link"/><origin xyz="-0.425 0 0" rpy="0 0 0"/><axis xyz="0 0 1"/><limit lower="-3.14159265" upper="3.14159265" effort="150" velocity="3.14159"/></joint>
  <link name="forearm_link">
    <visual><geometry><mesh filename="meshes/forearm_link.stl"/></geometry><material name="silver"/></visual>
    <visual><geometry><mesh filename="meshes/forearm_link_trim.stl"/></geometry><material name="blue"/></visual>
    <collision><origin xyz="-0.196125 0 0" rpy="0 -1.57079633 0"/><geometry><cylinder radius="0.055" length="0.39225"/></geometry></collision>
  </link>
  <joint name="wrist_1_joint" type="revolute"><parent link="forearm_link"/><child link="wrist_1_link"/><origin xyz="-0.39225 0 0" rpy="0 0 0"/><axis xyz="0 0 1"/><limit lower="-6.28318531" upper="6.28318531" effort="28" velocity="3.14159"/></joint>
  <link name="wrist_1_link">
    <visual><geometry><mesh filename="meshes/wrist_1_link.stl"/></geometry><material name="silver"/></visual>
    <visual><geometry><mesh filename="meshes/wrist_1_link_trim.stl"/></geometry><material name="blue"/></visual>
    <collision><origin xyz="0 0 0.054575" rpy="0 0 0"/><geometry><cylinder radius="0.045" length="0.10915"/></geometry></collision>
  </link>
  <joint name="wrist_2_joint" type="revolute"><parent link="wrist_1_link"/><child link="wrist_2_link"/><origin xyz="0 0 0.10915" rpy="1.57079633 0 0"/><axis xyz="0 0 1"/><limit lower="-6.28318531" upper="6.28318531" effort="28" velocity="3.14159"/></joint>
  <link name="wrist_2_link">
    <visual><geometry><mesh filename="meshes/wrist_2_link.stl"/></geometry><material name="silver"/></visual>
    <visual><geometry><mesh filename="meshes/wrist_2_link_trim.stl"/></geometry><material name="blue"/></visual>
    <collision><origin xyz="0 0 0.047325" rpy="0 0 0"/><geometry><cylinder radius="0.045" length="0.09465"/></geometry></collision>
  </link>
  <joint name="wrist_3_joint" type="revolute"><parent link="wrist_2_link"/><child link="wrist_3_link"/><origin xyz="0 0 0.09465" rpy="-1.57079633 0 0"/><axis xyz="0 0 1"/><limit lower="-6.28318531" upper="6.28318531" effort="28" velocity="3.14159"/></joint>
  <link name="wrist_3_link">
    <visual><geometry><mesh filename="meshes/wrist_3_link.stl"/></geometry><material name="silver"/></visual>
    <visual><geometry><mesh filename="meshes/wrist_3_link_trim.stl"/></geometry><material name="blue"/></visual>
    <collision><origin xyz="0 0 0.04115" rpy="0 0 0"/><geometry><cylinder radius="0.045" length="0.0823"/></geometry></collision>
  </link>
  <link name="tool0"/>
  <joint name="wrist_3-tool0_fixed_joint" type="fixed"><parent link="wrist_3_link"/><child link="tool0"/><origin xyz="0 0 0.0823" rpy="0 0 0"/></joint>
</robot>
