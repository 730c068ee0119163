<?xml version="1.0"?>
<!-- The dual-arm free-flying robot of Rathee & Pathak (2015), Table 2: a 4 kg base (0.4 kg m^2)
     with a mission arm and a balance arm of two 0.2942 kg links each (0.4 m and 0.3 m, CMs at
     mid-length, 0.03 and 0.02 kg m^2), shoulders 0.5 m either side of the base CM. The paper gives
     one inertia per body; the tensors here are isotropic with that value (only the z component
     matters for the planar motion). All joints turn about +z: a planar robot. -->
<robot name="rathee_pathak_2015">
  <link name="base">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="4"/>
      <inertia ixx="0.4" iyy="0.4" izz="0.4" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>

  <joint name="mission_shoulder" type="continuous">
    <parent link="base"/>
    <child link="mission_link1"/>
    <origin xyz="0.5 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <link name="mission_link1">
    <inertial>
      <origin xyz="0.2 0 0" rpy="0 0 0"/>
      <mass value="0.2942"/>
      <inertia ixx="0.03" iyy="0.03" izz="0.03" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <joint name="mission_elbow" type="continuous">
    <parent link="mission_link1"/>
    <child link="mission_link2"/>
    <origin xyz="0.4 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <link name="mission_link2">
    <inertial>
      <origin xyz="0.15 0 0" rpy="0 0 0"/>
      <mass value="0.2942"/>
      <inertia ixx="0.02" iyy="0.02" izz="0.02" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <!-- the gripper's mass is part of link 2 (Table 2); this frame marks the tip -->
  <joint name="mission_tip" type="fixed">
    <parent link="mission_link2"/>
    <child link="mission_gripper"/>
    <origin xyz="0.3 0 0" rpy="0 0 0"/>
  </joint>
  <link name="mission_gripper"/>

  <joint name="balance_shoulder" type="continuous">
    <parent link="base"/>
    <child link="balance_link1"/>
    <origin xyz="-0.5 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <link name="balance_link1">
    <inertial>
      <origin xyz="0.2 0 0" rpy="0 0 0"/>
      <mass value="0.2942"/>
      <inertia ixx="0.03" iyy="0.03" izz="0.03" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <joint name="balance_elbow" type="continuous">
    <parent link="balance_link1"/>
    <child link="balance_link2"/>
    <origin xyz="0.4 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <link name="balance_link2">
    <inertial>
      <origin xyz="0.15 0 0" rpy="0 0 0"/>
      <mass value="0.2942"/>
      <inertia ixx="0.02" iyy="0.02" izz="0.02" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <joint name="balance_tip" type="fixed">
    <parent link="balance_link2"/>
    <child link="balance_gripper"/>
    <origin xyz="0.3 0 0" rpy="0 0 0"/>
  </joint>
  <link name="balance_gripper"/>
</robot>
