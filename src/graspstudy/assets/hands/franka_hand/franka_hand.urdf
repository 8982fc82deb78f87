<?xml version="1.0"?>
<!--
  The Franka Emika Hand (Panda), a parallel-jaw gripper, as a URDF for graspstudy.

  Sources of the numbers (metres, kilograms, newtons):
  - Franka Emika, Panda datasheet (Franka Hand): stroke 80 mm (40 mm per finger), grasping
    force 70 N continuous and 140 N at most.
  - franka_description (Franka Emika, Apache-2.0), robots/common/franka_hand.xacro: the finger
    joints 58.4 mm above the flange, prismatic along the hand's y axis, 0 to 40 mm each; the
    TCP 103.4 mm above the flange; each finger's collision boxes (screw mount, carriage sledge,
    diagonal finger, rubber tip), used here as they are; the hand's collision capsule (radius
    40 mm, 100 mm long along y, its centre 40 mm above the flange), here the box that encloses
    it, cut at the finger joints' height.
  - franka_description, robots/fer/inertials.yaml: the hand 0.73 kg, each finger 0.015 kg,
    their inertias.
  Collision geometry uses the same primitives as the visuals.

  Frames: the hand link's origin is the flange centre, +z out of the flange towards the
  fingers (the approach direction), +y from the right finger towards the left one. Unlike
  franka_description, where a joint's value is the finger's opening, here both finger joints
  close for positive values: 0 is open (80 mm between the rubber tips), 0.04 closed (they
  meet on the hand's axis), so that the trial closes every hand the same way.
-->
<robot name="franka_hand">
  <material name="hand"><color rgba="0.9 0.9 0.9 1"/></material>
  <material name="finger"><color rgba="0.25 0.25 0.25 1"/></material>

  <!-- the hand: 0.73 kg; the box enclosing franka_description's capsule up to the fingers -->
  <link name="hand">
    <inertial>
      <origin xyz="-0.01 0 0.03"/>
      <mass value="0.73"/>
      <inertia ixx="0.001" iyy="0.0025" izz="0.0017" ixy="0" ixz="0" iyz="0"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0292"/>
      <geometry><box size="0.08 0.18 0.0584"/></geometry>
      <material name="hand"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.0292"/>
      <geometry><box size="0.08 0.18 0.0584"/></geometry>
    </collision>
  </link>
  <!-- left finger: 40 mm of stroke, closing along -y; 140 N the Hand's largest force -->
  <joint name="left_finger_joint" type="prismatic">
    <parent link="hand"/>
    <child link="left_finger"/>
    <origin xyz="0 0.04 0.0584"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0" upper="0.04" effort="140" velocity="0.2"/>
  </joint>
  <!-- left finger: 0.015 kg; its rubber tip's inner face on the hand's axis when closed -->
  <link name="left_finger">
    <inertial>
      <mass value="0.015"/>
      <inertia ixx="2.375e-06" iyy="2.375e-06" izz="7.5e-07" ixy="0" ixz="0" iyz="0"/>
    </inertial>
    <visual>
      <origin xyz="0 0.0185 0.011"/>
      <geometry><box size="0.022 0.015 0.02"/></geometry>
      <material name="finger"/>
    </visual>
    <visual>
      <origin xyz="0 0.0068 0.0022"/>
      <geometry><box size="0.022 0.0088 0.0038"/></geometry>
      <material name="finger"/>
    </visual>
    <visual>
      <origin xyz="0 0.0159 0.02835" rpy="0.5235988 0 0"/>
      <geometry><box size="0.0175 0.007 0.0235"/></geometry>
      <material name="finger"/>
    </visual>
    <visual>
      <origin xyz="0 0.00758 0.04525"/>
      <geometry><box size="0.0175 0.0152 0.0185"/></geometry>
      <material name="finger"/>
    </visual>
    <collision>
      <origin xyz="0 0.0185 0.011"/>
      <geometry><box size="0.022 0.015 0.02"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0.0068 0.0022"/>
      <geometry><box size="0.022 0.0088 0.0038"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0.0159 0.02835" rpy="0.5235988 0 0"/>
      <geometry><box size="0.0175 0.007 0.0235"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0.00758 0.04525"/>
      <geometry><box size="0.0175 0.0152 0.0185"/></geometry>
    </collision>
  </link>
  <!-- right finger: the left one mirrored in y, closing along +y -->
  <joint name="right_finger_joint" type="prismatic">
    <parent link="hand"/>
    <child link="right_finger"/>
    <origin xyz="0 -0.04 0.0584"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="0.04" effort="140" velocity="0.2"/>
  </joint>
  <link name="right_finger">
    <inertial>
      <mass value="0.015"/>
      <inertia ixx="2.375e-06" iyy="2.375e-06" izz="7.5e-07" ixy="0" ixz="0" iyz="0"/>
    </inertial>
    <visual>
      <origin xyz="0 -0.0185 0.011"/>
      <geometry><box size="0.022 0.015 0.02"/></geometry>
      <material name="finger"/>
    </visual>
    <visual>
      <origin xyz="0 -0.0068 0.0022"/>
      <geometry><box size="0.022 0.0088 0.0038"/></geometry>
      <material name="finger"/>
    </visual>
    <visual>
      <origin xyz="0 -0.0159 0.02835" rpy="-0.5235988 0 0"/>
      <geometry><box size="0.0175 0.007 0.0235"/></geometry>
      <material name="finger"/>
    </visual>
    <visual>
      <origin xyz="0 -0.00758 0.04525"/>
      <geometry><box size="0.0175 0.0152 0.0185"/></geometry>
      <material name="finger"/>
    </visual>
    <collision>
      <origin xyz="0 -0.0185 0.011"/>
      <geometry><box size="0.022 0.015 0.02"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 -0.0068 0.0022"/>
      <geometry><box size="0.022 0.0088 0.0038"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 -0.0159 0.02835" rpy="-0.5235988 0 0"/>
      <geometry><box size="0.0175 0.007 0.0235"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 -0.00758 0.04525"/>
      <geometry><box size="0.0175 0.0152 0.0185"/></geometry>
    </collision>
  </link>
</robot>
