<?xml version="1.0"?>
<!-- DARKO-like mobile manipulator for fdit: a base that drives along x (one prismatic joint)
     carrying a 7-DoF arm with the Franka Emika Panda's published kinematics (Craig DH:
     d1 = 0.333, d3 = 0.316, a4 = 0.0825, a5 = -0.0825, d5 = 0.384, a7 = 0.088, flange d = 0.107 m)
     and joint limits, and a parallel gripper. Every joint origin is Craig's
     RotX(alpha) TransX(a) TransZ(d) written as xyz = (a, -d sin(alpha), d cos(alpha)), rpy = (alpha, 0, 0).
     Geometry is primitives sized to cover the links (a capsule is a cylinder with a sphere on
     each end), drawn with the same primitives: a model built from public kinematic data, not
     the manufacturer's meshes. -->
<robot name="darko">
  <material name="panda_white"><color rgba="0.93 0.93 0.92 1"/></material>
  <material name="panda_dark"><color rgba="0.22 0.22 0.24 1"/></material>
  <material name="base_gray"><color rgba="0.35 0.36 0.38 1"/></material>
  <material name="base_top"><color rgba="0.55 0.56 0.58 1"/></material>
  <material name="rubber"><color rgba="0.08 0.08 0.08 1"/></material>

  <!-- The world frame at floor level; the base slides along its x axis. -->
  <link name="world_base"/>
  <joint name="base_x" type="prismatic">
    <parent link="world_base"/>
    <child link="base_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.6000" upper="0.6000" effort="87" velocity="2.175"/>
  </joint>
  <!-- Mobile base: a box from 2 cm above the floor to 0.42 m and the arm mount on top; the wheels
       are drawn only (they lie inside the box but for the 2 cm under it). -->
  <link name="base_link">
    <visual>
      <origin xyz="0 0 0.22" rpy="0 0 0"/>
      <geometry><box size="0.7 0.56 0.4"/></geometry>
      <material name="base_gray"/>
    </visual>
    <visual>
      <origin xyz="0 0.08 0.47" rpy="0 0 0"/>
      <geometry><box size="0.24 0.24 0.1"/></geometry>
      <material name="base_top"/>
    </visual>
    <visual>
      <origin xyz="-0.24 -0.22 0.1" rpy="1.57079632679 0 0"/>
      <geometry><cylinder radius="0.1" length="0.08"/></geometry>
      <material name="rubber"/>
    </visual>
    <visual>
      <origin xyz="-0.24 0.22 0.1" rpy="1.57079632679 0 0"/>
      <geometry><cylinder radius="0.1" length="0.08"/></geometry>
      <material name="rubber"/>
    </visual>
    <visual>
      <origin xyz="0.24 -0.22 0.1" rpy="1.57079632679 0 0"/>
      <geometry><cylinder radius="0.1" length="0.08"/></geometry>
      <material name="rubber"/>
    </visual>
    <visual>
      <origin xyz="0.24 0.22 0.1" rpy="1.57079632679 0 0"/>
      <geometry><cylinder radius="0.1" length="0.08"/></geometry>
      <material name="rubber"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.22" rpy="0 0 0"/>
      <geometry><box size="0.7 0.56 0.4"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0.08 0.47" rpy="0 0 0"/>
      <geometry><box size="0.24 0.24 0.1"/></geometry>
    </collision>
  </link>
  <joint name="arm_mount" type="fixed">
    <parent link="base_link"/>
    <child link="panda_link0"/>
    <origin xyz="0 0.08 0.52" rpy="0 0 1.57079632679"/>
  </joint>
  <!-- Arm base. -->
  <link name="panda_link0">
    <visual>
      <origin xyz="0 0 0.1" rpy="0 0 0"/>
      <geometry><cylinder radius="0.09" length="0.2"/></geometry>
      <material name="panda_white"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.1" rpy="0 0 0"/>
      <geometry><cylinder radius="0.09" length="0.2"/></geometry>
    </collision>
  </link>
  <joint name="panda_joint1" type="revolute">
    <parent link="panda_link0"/>
    <child link="panda_link1"/>
    <origin xyz="0 0 0.333" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" effort="87" velocity="2.175"/>
  </joint>
  <!-- Shoulder column up to joint 2. -->
  <link name="panda_link1">
    <visual>
      <origin xyz="0 0 -0.0765" rpy="0 0 0"/>
      <geometry><cylinder radius="0.075" length="0.153"/></geometry>
      <material name="panda_white"/>
    </visual>
    <visual>
      <origin xyz="0 0 -0.153" rpy="0 0 0"/>
      <geometry><sphere radius="0.075"/></geometry>
      <material name="panda_white"/>
    </visual>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.075"/></geometry>
      <material name="panda_white"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.0765" rpy="0 0 0"/>
      <geometry><cylinder radius="0.075" length="0.153"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 -0.153" rpy="0 0 0"/>
      <geometry><sphere radius="0.075"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.075"/></geometry>
    </collision>
  </link>
  <joint name="panda_joint2" type="revolute">
    <parent link="panda_link1"/>
    <child link="panda_link2"/>
    <origin xyz="0 0 0" rpy="-1.57079632679 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.7628" upper="1.7628" effort="87" velocity="2.175"/>
  </joint>
  <!-- Joint-2 housing and the lower upper arm. -->
  <link name="panda_link2">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.075" length="0.13"/></geometry>
      <material name="panda_white"/>
    </visual>
    <visual>
      <origin xyz="0 -0.08 0" rpy="0 1.57079632679 -1.57079632679"/>
      <geometry><cylinder radius="0.065" length="0.16"/></geometry>
      <material name="panda_white"/>
    </visual>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.065"/></geometry>
      <material name="panda_white"/>
    </visual>
    <visual>
      <origin xyz="0 -0.16 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.065"/></geometry>
      <material name="panda_white"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.075" length="0.13"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 -0.08 0" rpy="0 1.57079632679 -1.57079632679"/>
      <geometry><cylinder radius="0.065" length="0.16"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.065"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 -0.16 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.065"/></geometry>
    </collision>
  </link>
  <joint name="panda_joint3" type="revolute">
    <parent link="panda_link2"/>
    <child link="panda_link3"/>
    <origin xyz="0 -0.316 0" rpy="1.57079632679 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" effort="87" velocity="2.175"/>
  </joint>
  <!-- Upper arm to the elbow. -->
  <link name="panda_link3">
    <visual>
      <origin xyz="0 0 -0.08" rpy="0 0 0"/>
      <geometry><cylinder radius="0.065" length="0.12"/></geometry>
      <material name="panda_white"/>
    </visual>
    <visual>
      <origin xyz="0 0 -0.14" rpy="0 0 0"/>
      <geometry><sphere radius="0.065"/></geometry>
      <material name="panda_white"/>
    </visual>
    <visual>
      <origin xyz="0 0 -0.02" rpy="0 0 0"/>
      <geometry><sphere radius="0.065"/></geometry>
      <material name="panda_white"/>
    </visual>
    <visual>
      <origin xyz="0.04125 0 -0.01" rpy="0 1.33296039934 0"/>
      <geometry><cylinder radius="0.055" length="0.0848896342317"/></geometry>
      <material name="panda_white"/>
    </visual>
    <visual>
      <origin xyz="0.0825 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.055"/></geometry>
      <material name="panda_white"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.08" rpy="0 0 0"/>
      <geometry><cylinder radius="0.065" length="0.12"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 -0.14" rpy="0 0 0"/>
      <geometry><sphere radius="0.065"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 -0.02" rpy="0 0 0"/>
      <geometry><sphere radius="0.065"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.04125 0 -0.01" rpy="0 1.33296039934 0"/>
      <geometry><cylinder radius="0.055" length="0.0848896342317"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.0825 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.055"/></geometry>
    </collision>
  </link>
  <joint name="panda_joint4" type="revolute">
    <parent link="panda_link3"/>
    <child link="panda_link4"/>
    <origin xyz="0.0825 0 0" rpy="1.57079632679 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.0718" upper="-0.0698" effort="87" velocity="2.175"/>
  </joint>
  <!-- Elbow housing and the start of the forearm. -->
  <link name="panda_link4">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.065" length="0.13"/></geometry>
      <material name="panda_white"/>
    </visual>
    <visual>
      <origin xyz="-0.04125 0.06 0" rpy="0 1.57079632679 2.17308367293"/>
      <geometry><cylinder radius="0.06" length="0.145623658792"/></geometry>
      <material name="panda_white"/>
    </visual>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.06"/></geometry>
      <material name="panda_white"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.065" length="0.13"/></geometry>
    </collision>
    <collision>
      <origin xyz="-0.04125 0.06 0" rpy="0 1.57079632679 2.17308367293"/>
      <geometry><cylinder radius="0.06" length="0.145623658792"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.06"/></geometry>
    </collision>
  </link>
  <joint name="panda_joint5" type="revolute">
    <parent link="panda_link4"/>
    <child link="panda_link5"/>
    <origin xyz="-0.0825 0.384 0" rpy="-1.57079632679 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" effort="87" velocity="2.175"/>
  </joint>
  <!-- Forearm. -->
  <link name="panda_link5">
    <visual>
      <origin xyz="0 0 -0.185" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.15"/></geometry>
      <material name="panda_white"/>
    </visual>
    <visual>
      <origin xyz="0 0 -0.26" rpy="0 0 0"/>
      <geometry><sphere radius="0.06"/></geometry>
      <material name="panda_white"/>
    </visual>
    <visual>
      <origin xyz="0 0 -0.11" rpy="0 0 0"/>
      <geometry><sphere radius="0.06"/></geometry>
      <material name="panda_white"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.185" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.15"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 -0.26" rpy="0 0 0"/>
      <geometry><sphere radius="0.06"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 -0.11" rpy="0 0 0"/>
      <geometry><sphere radius="0.06"/></geometry>
    </collision>
  </link>
  <joint name="panda_joint6" type="revolute">
    <parent link="panda_link5"/>
    <child link="panda_link6"/>
    <origin xyz="0 0 0" rpy="1.57079632679 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.0175" upper="3.7525" effort="87" velocity="2.175"/>
  </joint>
  <!-- Wrist housing and the offset to joint 7. -->
  <link name="panda_link6">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.12"/></geometry>
      <material name="panda_white"/>
    </visual>
    <visual>
      <origin xyz="0.044 0 0" rpy="0 1.57079632679 0"/>
      <geometry><cylinder radius="0.055" length="0.088"/></geometry>
      <material name="panda_white"/>
    </visual>
    <visual>
      <origin xyz="0.088 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.055"/></geometry>
      <material name="panda_white"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.12"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.044 0 0" rpy="0 1.57079632679 0"/>
      <geometry><cylinder radius="0.055" length="0.088"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.088 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.055"/></geometry>
    </collision>
  </link>
  <joint name="panda_joint7" type="revolute">
    <parent link="panda_link6"/>
    <child link="panda_link7"/>
    <origin xyz="0.088 0 0" rpy="1.57079632679 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" effort="87" velocity="2.175"/>
  </joint>
  <!-- Joint-7 housing down to the flange. -->
  <link name="panda_link7">
    <visual>
      <origin xyz="0 0 0.03" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.08"/></geometry>
      <material name="panda_white"/>
    </visual>
    <visual>
      <origin xyz="0 0 -0.01" rpy="0 0 0"/>
      <geometry><sphere radius="0.05"/></geometry>
      <material name="panda_white"/>
    </visual>
    <visual>
      <origin xyz="0 0 0.07" rpy="0 0 0"/>
      <geometry><sphere radius="0.05"/></geometry>
      <material name="panda_white"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.03" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.08"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 -0.01" rpy="0 0 0"/>
      <geometry><sphere radius="0.05"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 0.07" rpy="0 0 0"/>
      <geometry><sphere radius="0.05"/></geometry>
    </collision>
  </link>
  <!-- Flange, 0.107 m beyond joint 7. -->
  <link name="panda_link8"/>
  <joint name="panda_joint8" type="fixed">
    <parent link="panda_link7"/>
    <child link="panda_link8"/>
    <origin xyz="0 0 0.107" rpy="0 0 0"/>
  </joint>
  <joint name="panda_hand_joint" type="fixed">
    <parent link="panda_link8"/>
    <child link="panda_hand"/>
    <origin xyz="0 0 0" rpy="0 0 -0.785398163397"/>
  </joint>
  <!-- Parallel gripper, fingers closed on the handle of the carried container. -->
  <link name="panda_hand">
    <visual>
      <origin xyz="0 0 0.03" rpy="0 0 0"/>
      <geometry><box size="0.05 0.2 0.06"/></geometry>
      <material name="panda_dark"/>
    </visual>
    <visual>
      <origin xyz="0 0.03 0.0834" rpy="0 0 0"/>
      <geometry><box size="0.02 0.015 0.05"/></geometry>
      <material name="panda_dark"/>
    </visual>
    <visual>
      <origin xyz="0 -0.03 0.0834" rpy="0 0 0"/>
      <geometry><box size="0.02 0.015 0.05"/></geometry>
      <material name="panda_dark"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.03" rpy="0 0 0"/>
      <geometry><box size="0.05 0.2 0.06"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0.03 0.0834" rpy="0 0 0"/>
      <geometry><box size="0.02 0.015 0.05"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 -0.03 0.0834" rpy="0 0 0"/>
      <geometry><box size="0.02 0.015 0.05"/></geometry>
    </collision>
  </link>
  <!-- Tool centre point between the finger tips; scenes attach the carried box here. -->
  <link name="panda_tcp"/>
  <joint name="panda_tcp_joint" type="fixed">
    <parent link="panda_hand"/>
    <child link="panda_tcp"/>
    <origin xyz="0 0 0.1034" rpy="0 0 0"/>
  </joint>
</robot>
