<?xml version="1.0"?>
<!-- A servicing spacecraft with three arms (an example of a 3D robot for spacerobot-fmu):
     a 150 kg bus with a four-joint grapple arm on its +x face, a three-joint tool arm on its -x
     face and a three-joint camera boom on its +y face. Joint axes point in different directions,
     frames are rotated (rpy), link CMs sit off the link axes, inertia tensors are full, fixed
     joints carry a camera mid-arm and mark each arm's tip. -->
<robot name="servicer">
  <link name="bus">
    <inertial>
      <!-- the CM is off the bus frame origin, the principal axes are turned -->
      <origin xyz="0.02 -0.01 0.05" rpy="0.02 -0.03 0.1"/>
      <mass value="150"/>
      <inertia ixx="22" iyy="26" izz="18" ixy="0.4" ixz="-0.3" iyz="0.2"/>
    </inertial>
  </link>
  <!-- a star tracker fixed to the bus: merged into the base body -->
  <joint name="star_tracker_mount" type="fixed">
    <parent link="bus"/>
    <child link="star_tracker"/>
    <origin xyz="-0.3 0.4 0.45" rpy="0 0.5 0"/>
  </joint>
  <link name="star_tracker">
    <inertial>
      <origin xyz="0 0 0.05"/>
      <mass value="2.5"/>
      <inertia ixx="0.01" iyy="0.01" izz="0.004" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>

  <!-- grapple arm: shoulder yaw, shoulder pitch, elbow pitch, wrist roll -->
  <joint name="grapple_shoulder_yaw" type="continuous">
    <parent link="bus"/>
    <child link="grapple_l1"/>
    <origin xyz="0.6 0.1 0.2" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <link name="grapple_l1">
    <inertial>
      <origin xyz="0.05 0 0.04"/>
      <mass value="4.0"/>
      <inertia ixx="0.02" iyy="0.025" izz="0.018" ixy="0.001" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <joint name="grapple_shoulder_pitch" type="revolute">
    <parent link="grapple_l1"/>
    <child link="grapple_l2"/>
    <origin xyz="0.1 0 0.08" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2" upper="2" effort="50" velocity="1"/>
  </joint>
  <link name="grapple_l2">
    <inertial>
      <origin xyz="0.3 0.01 0" rpy="0 0 0.05"/>
      <mass value="5.0"/>
      <inertia ixx="0.01" iyy="0.16" izz="0.16" ixy="0.002" ixz="0.001" iyz="0"/>
    </inertial>
  </link>
  <joint name="grapple_elbow" type="revolute">
    <parent link="grapple_l2"/>
    <child link="grapple_l3"/>
    <origin xyz="0.6 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.5" upper="2.5" effort="30" velocity="1"/>
  </joint>
  <link name="grapple_l3">
    <inertial>
      <origin xyz="0.25 0 0.01"/>
      <mass value="3.5"/>
      <inertia ixx="0.008" iyy="0.08" izz="0.08" ixy="0" ixz="0.001" iyz="0"/>
    </inertial>
  </link>
  <!-- a camera on the forearm: merged into grapple_l3 -->
  <joint name="grapple_camera_mount" type="fixed">
    <parent link="grapple_l3"/>
    <child link="grapple_camera"/>
    <origin xyz="0.3 0 0.06" rpy="0 -0.3 0"/>
  </joint>
  <link name="grapple_camera">
    <inertial>
      <origin xyz="0 0 0.02"/>
      <mass value="0.8"/>
      <inertia ixx="0.001" iyy="0.001" izz="0.0008" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <joint name="grapple_wrist_roll" type="continuous">
    <parent link="grapple_l3"/>
    <child link="grapple_hand"/>
    <origin xyz="0.5 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
  </joint>
  <link name="grapple_hand">
    <inertial>
      <origin xyz="0.08 0 0"/>
      <mass value="2.0"/>
      <inertia ixx="0.006" iyy="0.005" izz="0.005" ixy="0" ixz="0" iyz="0.0005"/>
    </inertial>
  </link>
  <joint name="grapple_tcp" type="fixed">
    <parent link="grapple_hand"/>
    <child link="grapple_tool_point"/>
    <origin xyz="0.18 0 0"/>
  </joint>
  <link name="grapple_tool_point"/>

  <!-- tool arm on the -x face, its base frame turned by 180 degrees about z -->
  <joint name="tool_roll" type="continuous">
    <parent link="bus"/>
    <child link="tool_l1"/>
    <origin xyz="-0.6 -0.1 0.1" rpy="0 0 3.141592653589793"/>
    <axis xyz="1 0 0"/>
  </joint>
  <link name="tool_l1">
    <inertial>
      <origin xyz="0.06 0 0"/>
      <mass value="3.0"/>
      <inertia ixx="0.012" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <joint name="tool_pitch" type="revolute">
    <parent link="tool_l1"/>
    <child link="tool_l2"/>
    <origin xyz="0.12 0 0" rpy="0.3 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2" upper="2" effort="30" velocity="1"/>
  </joint>
  <link name="tool_l2">
    <inertial>
      <origin xyz="0.2 0 0.02"/>
      <mass value="3.0"/>
      <inertia ixx="0.006" iyy="0.05" izz="0.05" ixy="0" ixz="0.002" iyz="0"/>
    </inertial>
  </link>
  <joint name="tool_yaw" type="revolute">
    <parent link="tool_l2"/>
    <child link="tool_l3"/>
    <origin xyz="0.4 0 0"/>
    <axis xyz="0 0.6 0.8"/>
    <limit lower="-2" upper="2" effort="20" velocity="1"/>
  </joint>
  <link name="tool_l3">
    <inertial>
      <origin xyz="0.15 0.01 0"/>
      <mass value="2.0"/>
      <inertia ixx="0.004" iyy="0.02" izz="0.021" ixy="0.0005" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <joint name="tool_tip" type="fixed">
    <parent link="tool_l3"/>
    <child link="tool_end"/>
    <origin xyz="0.3 0 0"/>
  </joint>
  <link name="tool_end"/>

  <!-- camera boom on the +y face, mounted with a tilted frame -->
  <joint name="boom_base" type="continuous">
    <parent link="bus"/>
    <child link="boom_l1"/>
    <origin xyz="0 0.55 0.3" rpy="-1.5707963267948966 0 0.2"/>
    <axis xyz="0 0 1"/>
  </joint>
  <link name="boom_l1">
    <inertial>
      <origin xyz="0 0 0.05"/>
      <mass value="1.5"/>
      <inertia ixx="0.004" iyy="0.004" izz="0.003" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <joint name="boom_hinge" type="revolute">
    <parent link="boom_l1"/>
    <child link="boom_l2"/>
    <origin xyz="0 0 0.1"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1.5" upper="1.5" effort="10" velocity="1"/>
  </joint>
  <link name="boom_l2">
    <inertial>
      <origin xyz="0 0 0.35"/>
      <mass value="2.0"/>
      <inertia ixx="0.08" iyy="0.08" izz="0.002" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <joint name="boom_pan" type="continuous">
    <parent link="boom_l2"/>
    <child link="boom_head"/>
    <origin xyz="0 0 0.7"/>
    <axis xyz="0.1 0 1"/>
  </joint>
  <link name="boom_head">
    <inertial>
      <origin xyz="0.03 0 0.05"/>
      <mass value="1.2"/>
      <inertia ixx="0.003" iyy="0.004" izz="0.002" ixy="0" ixz="0.0003" iyz="0"/>
    </inertial>
  </link>
  <joint name="boom_lens" type="fixed">
    <parent link="boom_head"/>
    <child link="boom_lens_point"/>
    <origin xyz="0.1 0 0.08"/>
  </joint>
  <link name="boom_lens_point"/>
</robot>
