<?xml version="1.0"?>
<!-- A joint whose parent is its own child (found by fuzzing: urdfdom accepts it, chains walked forever). -->
<robot name="loop">
  <link name="base"/>
  <link name="arm"/>
  <joint name="shoulder" type="revolute"><parent link="base"/><child link="arm"/>
    <axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
  <joint name="twist" type="fixed"><parent link="arm"/><child link="arm"/></joint>
</robot>
