<?xml version="1.0"?>
<package format="2">
  <name>nss_ros_meshes</name>
  <version>0.1.0</version>
  <description>Meshes found through ROS_PACKAGE_PATH (Nullspace Studio fixture).</description>
  <maintainer email="dev@nullspacestudio.org">Nullspace Studio</maintainer>
  <license>MIT</license>
</package>
