<?xml version="1.0"?>
<!-- Test robot: a revolute joint, a prismatic joint, a mimic finger, and meshes by package://, file:// and relative URIs. -->
<robot name="two_link">
  <link name="base"><visual><geometry><mesh filename="package://demo_pkg/meshes/cup.stl" scale="0.5 0.5 0.5"/></geometry></visual></link>
  <link name="arm"><collision><geometry><mesh filename="pkgroot/demo_pkg/meshes/cup.stl"/></geometry></collision></link>
  <link name="slider"><visual><geometry><mesh filename="package://missing_pkg/meshes/nothing.stl"/></geometry></visual></link>
  <link name="finger_a"/>
  <link name="finger_b"/>
  <link name="tip"/>
  <joint name="shoulder" type="revolute"><parent link="base"/><child link="arm"/><origin xyz="0 0 0.1" rpy="0 0 0"/>
    <axis xyz="0 0 2"/><limit lower="-1.5" upper="1.5" effort="10" velocity="1"/></joint>
  <joint name="slide" type="prismatic"><parent link="arm"/><child link="slider"/><origin xyz="0.3 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/><limit lower="0" upper="0.2" effort="10" velocity="1"/></joint>
  <joint name="finger_a_joint" type="revolute"><parent link="slider"/><child link="finger_a"/><origin xyz="0.05 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
  <joint name="finger_b_joint" type="revolute"><parent link="finger_a"/><child link="finger_b"/><origin xyz="0.04 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/><limit lower="-2" upper="2" effort="1" velocity="1"/><mimic joint="finger_a_joint" multiplier="2" offset="0.1"/></joint>
  <joint name="tip_joint" type="fixed"><parent link="finger_b"/><child link="tip"/><origin xyz="0.03 0 0" rpy="0 0 0"/></joint>
</robot>
