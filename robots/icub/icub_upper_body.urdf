<?xml version="1.0"?>
<!-- iCub upper body (v2.x): torso 3 DoF and both 7-DoF arms with a palm frame per arm, written for Nullspace
     Studio from the iKin iCubArm DH table (with torso) and the icub-models v2.5 joint limits. Frames: "root_link" is the
     iCub root (z up, x backwards, y to the right); the base transform H0 turns it into DH frame 0; link frames are the DH
     frames before each fixed part; "l_hand_dh_frame" / "r_hand_dh_frame" are the palm frames as in iKin.
     Velocity limits: 100 deg/s, efforts 20 N m (the upstream URDF only carries placeholders). Visuals: meshes/ (pelvis, chest, head, arms, hands;
     written by ../make-link-meshes.py); collisions: capsules as cylinders. -->
<robot name="icub_upper_body">
  <material name="white"><color rgba="0.92 0.92 0.92 1"/></material>
  <material name="dark"><color rgba="0.28 0.29 0.31 1"/></material>
  <link name="root_link">
    <visual><geometry><mesh filename="meshes/root_link.stl"/></geometry><material name="white"/></visual>
    <visual><geometry><mesh filename="meshes/root_link_trim.stl"/></geometry><material name="dark"/></visual>
    <collision><origin xyz="0 0 -0.05" rpy="0 0 0"/><geometry><box size="0.08 0.16 0.1"/></geometry></collision>
  </link>
  <joint name="torso_pitch" type="revolute"><parent link="root_link"/><child link="torso_pitch_link"/><origin xyz="0 0 0" rpy="1.57079633 -1.57079633 0"/><axis xyz="0 0 1"/><limit lower="-0.34906585" upper="1.22173048" effort="20" velocity="1.745329"/></joint>
  <link name="torso_pitch_link">
    <visual><geometry><mesh filename="meshes/torso_pitch_link_trim.stl"/></geometry><material name="dark"/></visual>
    <collision><origin xyz="0.016 0 0" rpy="0 1.57079633 0"/><geometry><cylinder radius="0.04" length="0.032"/></geometry></collision>
  </link>
  <joint name="torso_roll" type="revolute"><parent link="torso_pitch_link"/><child link="torso_roll_link"/><origin xyz="0.032 0 0" rpy="1.57079633 0 0"/><axis xyz="0 0 1"/><limit lower="-0.523598776" upper="0.523598776" effort="20" velocity="1.745329"/></joint>
  <link name="torso_roll_link">
    <visual><origin xyz="0 0 -0.00275" rpy="3.14159265 0 0"/><geometry><cylinder radius="0.04" length="0.0055"/></geometry><material name="white"/></visual>
    <collision><origin xyz="0 0 -0.00275" rpy="3.14159265 0 0"/><geometry><cylinder radius="0.04" length="0.0055"/></geometry></collision>
  </link>
  <joint name="torso_yaw" type="revolute"><parent link="torso_roll_link"/><child link="torso_yaw_link"/><origin xyz="0 0 -0.0055" rpy="1.57079633 0 -1.57079633"/><axis xyz="0 0 1"/><limit lower="-0.872664626" upper="0.872664626" effort="20" velocity="1.745329"/></joint>
  <link name="torso_yaw_link">
    <visual><geometry><mesh filename="meshes/torso_yaw_link.stl"/></geometry><material name="white"/></visual>
    <visual><geometry><mesh filename="meshes/torso_yaw_link_trim.stl"/></geometry><material name="dark"/></visual>
    <collision><origin xyz="0 0 -0.12" rpy="0 0 0"/><geometry><cylinder radius="0.06" length="0.2"/></geometry></collision>
    <collision><origin xyz="0 0.0095 -0.273" rpy="0 0 0"/><geometry><sphere radius="0.07"/></geometry></collision>
  </link>
  <joint name="l_shoulder_pitch" type="revolute"><parent link="torso_yaw_link"/><child link="l_shoulder_pitch_link"/><origin xyz="-0.00604722934 0.0225685672 -0.1433" rpy="-1.57079633 0 1.83259571"/><axis xyz="0 0 1"/><limit lower="-1.66678944" upper="0.174532925" effort="20" velocity="1.745329"/></joint>
  <link name="l_shoulder_pitch_link">
    <visual><geometry><mesh filename="meshes/l_shoulder_pitch_link.stl"/></geometry><material name="white"/></visual>
    <collision><origin xyz="0 0 0.05387" rpy="0 0 0"/><geometry><cylinder radius="0.03" length="0.10774"/></geometry></collision>
  </link>
  <joint name="l_shoulder_roll" type="revolute"><parent link="l_shoulder_pitch_link"/><child link="l_shoulder_roll_link"/><origin xyz="0 0 0.10774" rpy="-1.57079633 0 1.57079633"/><axis xyz="0 0 1"/><limit lower="0" upper="2.80648944" effort="20" velocity="1.745329"/></joint>
  <link name="l_shoulder_roll_link">
    <visual><geometry><mesh filename="meshes/l_shoulder_roll_link.stl"/></geometry><material name="white"/></visual>
    <collision><geometry><sphere radius="0.03"/></geometry></collision>
  </link>
  <joint name="l_shoulder_yaw" type="revolute"><parent link="l_shoulder_roll_link"/><child link="l_shoulder_yaw_link"/><origin xyz="0 0 0" rpy="1.57079633 0 -1.57079633"/><axis xyz="0 0 1"/><limit lower="-0.645771823" upper="1.3962634" effort="20" velocity="1.745329"/></joint>
  <link name="l_shoulder_yaw_link">
    <visual><geometry><mesh filename="meshes/l_shoulder_yaw_link.stl"/></geometry><material name="white"/></visual>
    <collision><origin xyz="0.00194114284 0.0072444437 0.07614" rpy="-0.0948607929 0.025374322 -0.00120448194"/><geometry><cylinder radius="0.03" length="0.153016987"/></geometry></collision>
  </link>
  <joint name="l_elbow" type="revolute"><parent link="l_shoulder_yaw_link"/><child link="l_elbow_link"/><origin xyz="0.00388228568 0.0144888874 0.15228" rpy="-1.57079633 0 1.30899694"/><axis xyz="0 0 1"/><limit lower="0.261799388" upper="1.85004901" effort="20" velocity="1.745329"/></joint>
  <link name="l_elbow_link">
    <visual><geometry><mesh filename="meshes/l_elbow_link_trim.stl"/></geometry><material name="dark"/></visual>
    <collision><origin xyz="-0.0075 0 0" rpy="0 -1.57079633 0"/><geometry><cylinder radius="0.03" length="0.015"/></geometry></collision>
  </link>
  <joint name="l_wrist_prosup" type="revolute"><parent link="l_elbow_link"/><child link="l_wrist_prosup_link"/><origin xyz="-0.015 0 0" rpy="1.57079633 0 0"/><axis xyz="0 0 1"/><limit lower="-1.04719755" upper="1.04719755" effort="20" velocity="1.745329"/></joint>
  <link name="l_wrist_prosup_link">
    <visual><geometry><mesh filename="meshes/l_wrist_prosup_link.stl"/></geometry><material name="white"/></visual>
    <collision><origin xyz="0 0 0.07065" rpy="0 0 0"/><geometry><cylinder radius="0.025" length="0.1413"/></geometry></collision>
  </link>
  <joint name="l_wrist_pitch" type="revolute"><parent link="l_wrist_prosup_link"/><child link="l_wrist_pitch_link"/><origin xyz="0 0 0.1413" rpy="1.57079633 0 -1.57079633"/><axis xyz="0 0 1"/><limit lower="-1.3962634" upper="0.436332313" effort="20" velocity="1.745329"/></joint>
  <link name="l_wrist_pitch_link">
    <visual><geometry><mesh filename="meshes/l_wrist_pitch_link_trim.stl"/></geometry><material name="dark"/></visual>
    <collision><geometry><sphere radius="0.025"/></geometry></collision>
  </link>
  <joint name="l_wrist_yaw" type="revolute"><parent link="l_wrist_pitch_link"/><child link="l_wrist_yaw_link"/><origin xyz="0 0 0" rpy="1.57079633 0 1.57079633"/><axis xyz="0 0 1"/><limit lower="-0.34906585" upper="0.436332313" effort="20" velocity="1.745329"/></joint>
  <link name="l_wrist_yaw_link">
    <visual><geometry><mesh filename="meshes/l_wrist_yaw_link.stl"/></geometry><material name="white"/></visual>
    <visual><geometry><mesh filename="meshes/l_wrist_yaw_link_trim.stl"/></geometry><material name="dark"/></visual>
    <collision><origin xyz="0.03125 0 -0.01299" rpy="3.14159265 1.17684621 3.14159265"/><geometry><cylinder radius="0.025" length="0.0676846393"/></geometry></collision>
  </link>
  <link name="l_hand_dh_frame"/>
  <joint name="l_hand_dh_frame_fixed_joint" type="fixed"><parent link="l_wrist_yaw_link"/><child link="l_hand_dh_frame"/><origin xyz="0.0625 0 -0.02598" rpy="0 0 0"/></joint>
  <joint name="r_shoulder_pitch" type="revolute"><parent link="torso_yaw_link"/><child link="r_shoulder_pitch_link"/><origin xyz="0.00604722934 0.0225685672 -0.1433" rpy="1.57079633 0 -1.83259571"/><axis xyz="0 0 1"/><limit lower="-1.66678944" upper="0.174532925" effort="20" velocity="1.745329"/></joint>
  <link name="r_shoulder_pitch_link">
    <visual><geometry><mesh filename="meshes/r_shoulder_pitch_link.stl"/></geometry><material name="white"/></visual>
    <collision><origin xyz="0 0 -0.05387" rpy="3.14159265 0 0"/><geometry><cylinder radius="0.03" length="0.10774"/></geometry></collision>
  </link>
  <joint name="r_shoulder_roll" type="revolute"><parent link="r_shoulder_pitch_link"/><child link="r_shoulder_roll_link"/><origin xyz="0 0 -0.10774" rpy="1.57079633 0 -1.57079633"/><axis xyz="0 0 1"/><limit lower="0" upper="2.80648944" effort="20" velocity="1.745329"/></joint>
  <link name="r_shoulder_roll_link">
    <visual><geometry><mesh filename="meshes/r_shoulder_roll_link.stl"/></geometry><material name="white"/></visual>
    <collision><geometry><sphere radius="0.03"/></geometry></collision>
  </link>
  <joint name="r_shoulder_yaw" type="revolute"><parent link="r_shoulder_roll_link"/><child link="r_shoulder_yaw_link"/><origin xyz="0 0 0" rpy="-1.57079633 0 -1.57079633"/><axis xyz="0 0 1"/><limit lower="-0.645771823" upper="1.3962634" effort="20" velocity="1.745329"/></joint>
  <link name="r_shoulder_yaw_link">
    <visual><geometry><mesh filename="meshes/r_shoulder_yaw_link.stl"/></geometry><material name="white"/></visual>
    <collision><origin xyz="0.00194114284 0.0072444437 -0.07614" rpy="-3.04673186 0.025374322 -0.522394294"/><geometry><cylinder radius="0.03" length="0.153016987"/></geometry></collision>
  </link>
  <joint name="r_elbow" type="revolute"><parent link="r_shoulder_yaw_link"/><child link="r_elbow_link"/><origin xyz="0.00388228568 0.0144888874 -0.15228" rpy="-1.57079633 0 -1.83259571"/><axis xyz="0 0 1"/><limit lower="0.261799388" upper="1.85004901" effort="20" velocity="1.745329"/></joint>
  <link name="r_elbow_link">
    <visual><geometry><mesh filename="meshes/r_elbow_link_trim.stl"/></geometry><material name="dark"/></visual>
    <collision><origin xyz="0.0075 0 0" rpy="0 1.57079633 0"/><geometry><cylinder radius="0.03" length="0.015"/></geometry></collision>
  </link>
  <joint name="r_wrist_prosup" type="revolute"><parent link="r_elbow_link"/><child link="r_wrist_prosup_link"/><origin xyz="0.015 0 0" rpy="1.57079633 0 0"/><axis xyz="0 0 1"/><limit lower="-1.04719755" upper="1.04719755" effort="20" velocity="1.745329"/></joint>
  <link name="r_wrist_prosup_link">
    <visual><geometry><mesh filename="meshes/r_wrist_prosup_link.stl"/></geometry><material name="white"/></visual>
    <collision><origin xyz="0 0 -0.07065" rpy="3.14159265 0 0"/><geometry><cylinder radius="0.025" length="0.1413"/></geometry></collision>
  </link>
  <joint name="r_wrist_pitch" type="revolute"><parent link="r_wrist_prosup_link"/><child link="r_wrist_pitch_link"/><origin xyz="0 0 -0.1413" rpy="1.57079633 0 -1.57079633"/><axis xyz="0 0 1"/><limit lower="-1.3962634" upper="0.436332313" effort="20" velocity="1.745329"/></joint>
  <link name="r_wrist_pitch_link">
    <visual><geometry><mesh filename="meshes/r_wrist_pitch_link_trim.stl"/></geometry><material name="dark"/></visual>
    <collision><geometry><sphere radius="0.025"/></geometry></collision>
  </link>
  <joint name="r_wrist_yaw" type="revolute"><parent link="r_wrist_pitch_link"/><child link="r_wrist_yaw_link"/><origin xyz="0 0 0" rpy="1.57079633 0 1.57079633"/><axis xyz="0 0 1"/><limit lower="-0.34906585" upper="0.436332313" effort="20" velocity="1.745329"/></joint>
  <link name="r_wrist_yaw_link">
    <visual><geometry><mesh filename="meshes/r_wrist_yaw_link.stl"/></geometry><material name="white"/></visual>
    <visual><geometry><mesh filename="meshes/r_wrist_yaw_link_trim.stl"/></geometry><material name="dark"/></visual>
    <collision><origin xyz="-0.03125 3.82702125e-18 0.01299" rpy="-2.94612875e-16 -1.17684621 1.96587579e-16"/><geometry><cylinder radius="0.025" length="0.0676846393"/></geometry></collision>
  </link>
  <link name="r_hand_dh_frame"/>
  <joint name="r_hand_dh_frame_fixed_joint" type="fixed"><parent link="r_wrist_yaw_link"/><child link="r_hand_dh_frame"/><origin xyz="-0.0625 7.65404249e-18 0.02598" rpy="0 0 3.14159265"/></joint>
</robot>
