<?xml version="1.0"?>
<package format="2">
  <name>nss_arm_description</name>
  <version>0.1.0</version>
  <description>A test arm laid out as ROS description packages are (Nullspace Studio fixture).</description>
  <maintainer email="dev@nullspacestudio.org">Nullspace Studio</maintainer>
  <license>MIT</license>
</package>
