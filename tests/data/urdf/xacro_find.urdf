<?xml version="1.0"?>
<robot name="arm" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <!-- ${not_this}: comments are not xacro -->
  <link name="a">
    <visual>
      <geometry>
        <mesh filename="$(find arm_description)/meshes/a.stl"/>
      </geometry>
    </visual>
  </link>
</robot>
