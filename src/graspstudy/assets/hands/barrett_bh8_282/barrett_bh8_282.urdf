<?xml version="1.0"?>
<!--
  BarrettHand BH8-282, three fingers, as a URDF for graspstudy.

  Sources of the numbers (metres, kilograms, radians):
  - Barrett Technology, BH8-Series User Manual, kinematics (D-H) section: spread pivots of
    fingers 1 and 2 at Aw = 25 mm either side of the palm centre; knuckle offset A1 = 50 mm
    from the spread axis to the flexion (proximal) axis; proximal link A2 = 70 mm; distal
    link A3 = 50-58 mm (56 mm used here, to the fingertip pad).
  - Same manual, joint ranges: spread 0-180 degrees (0 to pi, fingers 1 and 2 coupled),
    proximal flexion 0-140 degrees (2.44 rad), distal 0-48 degrees (0.84 rad), the distal
    coupled to the proximal at about 1/3 (0.84 / 2.44) until TorqueSwitch breakaway.
  - BH8-282 datasheet: about 1.2 kg with its wrist; masses here: palm 0.5 kg, spread knuckle
    0.14 kg, proximal 0.06 kg, distal 0.04 kg per finger (about 1.2 kg in all).
  - Shapes: the palm is a 90 mm cylinder 75 mm deep behind the palm surface; finger links are
    boxes about the size of the real aluminium links (24 x 18 mm proximal, 22 x 16 mm distal).
    Collision geometry uses the same primitives as the visuals.

  Frames: the palm link's origin is the centre of the palm surface, +z out of the palm (the
  approach direction), +y from finger 3 (the thumb) towards fingers 1 and 2, x = y cross z.
  Every flexion joint closes its finger towards the palm's axis for positive angles.
-->
<robot name="barrett_bh8_282">
  <material name="palm"><color rgba="0.25 0.25 0.28 1"/></material>
  <material name="link"><color rgba="0.75 0.75 0.78 1"/></material>
  <material name="pad"><color rgba="0.15 0.15 0.15 1"/></material>

  <!-- palm: 0.5 kg, 90 mm across, 75 mm deep behind the palm surface (datasheet) -->
  <link name="palm">
    <inertial>
      <origin xyz="0 0 -0.0375"/>
      <mass value="0.5"/>
      <inertia ixx="4.9e-4" iyy="4.9e-4" izz="5.1e-4" ixy="0" ixz="0" iyz="0"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.0375"/>
      <geometry><cylinder radius="0.045" length="0.075"/></geometry>
      <material name="palm"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.0375"/>
      <geometry><cylinder radius="0.045" length="0.075"/></geometry>
    </collision>
  </link>
  <!-- f1 spread: 0 to pi about the palm normal, pivot Aw = 25 mm from the palm centre;
       fingers 1 and 2 turn in opposite senses (coupled in the controller) -->
  <joint name="f1_spread" type="revolute">
    <parent link="palm"/>
    <child link="f1_knuckle"/>
    <origin xyz="0.025 0.0 0"/>
    <axis xyz="0 0 -1"/>
    <limit lower="0" upper="3.1416" effort="2.0" velocity="2.0"/>
  </joint>
  <!-- f1 knuckle: the spread link, 0.14 kg, spanning the 50 mm knuckle offset A1 -->
  <link name="f1_knuckle">
    <inertial>
      <origin xyz="0 0.025 0.01"/>
      <mass value="0.14"/>
      <inertia ixx="3.383e-05" iyy="1.139e-05" izz="3.589e-05" ixy="0" ixz="0" iyz="0"/>
    </inertial>
    <visual>
      <origin xyz="0 0.025 0.01"/>
      <geometry><box size="0.024 0.05 0.02"/></geometry>
      <material name="link"/>
    </visual>
    <collision>
      <origin xyz="0 0.025 0.01"/>
      <geometry><box size="0.024 0.05 0.02"/></geometry>
    </collision>
  </link>
  <!-- f1 flexion: 0 to 2.44 rad (140 degrees), A1 = 50 mm from the spread axis -->
  <joint name="f1_proximal" type="revolute">
    <parent link="f1_knuckle"/>
    <child link="f1_proximal_link"/>
    <origin xyz="0 0.05 0.02"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="2.44" effort="2.0" velocity="3.0"/>
  </joint>
  <!-- f1 proximal link: A2 = 70 mm, 0.06 kg -->
  <link name="f1_proximal_link">
    <inertial>
      <origin xyz="0 0 0.035"/>
      <mass value="0.06"/>
      <inertia ixx="2.612e-05" iyy="2.738e-05" izz="4.500e-06" ixy="0" ixz="0" iyz="0"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.035"/>
      <geometry><box size="0.024 0.018 0.07"/></geometry>
      <material name="link"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.035"/>
      <geometry><box size="0.024 0.018 0.07"/></geometry>
    </collision>
  </link>
  <!-- f1 distal: 0 to 0.84 rad (48 degrees) at the end of the 70 mm proximal link -->
  <joint name="f1_distal" type="revolute">
    <parent link="f1_proximal_link"/>
    <child link="f1_distal_link"/>
    <origin xyz="0 0 0.07"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="0.84" effort="1.0" velocity="3.0"/>
  </joint>
  <!-- f1 distal link: A3 = 56 mm to the fingertip, 0.04 kg, rubber pad -->
  <link name="f1_distal_link">
    <inertial>
      <origin xyz="0 0 0.028"/>
      <mass value="0.04"/>
      <inertia ixx="1.131e-05" iyy="1.207e-05" izz="2.467e-06" ixy="0" ixz="0" iyz="0"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.028"/>
      <geometry><box size="0.022 0.016 0.056"/></geometry>
      <material name="pad"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.028"/>
      <geometry><box size="0.022 0.016 0.056"/></geometry>
    </collision>
  </link>
  <!-- f2 spread: 0 to pi about the palm normal, pivot Aw = 25 mm from the palm centre;
       fingers 1 and 2 turn in opposite senses (coupled in the controller) -->
  <joint name="f2_spread" type="revolute">
    <parent link="palm"/>
    <child link="f2_knuckle"/>
    <origin xyz="-0.025 0.0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="0" upper="3.1416" effort="2.0" velocity="2.0"/>
  </joint>
  <!-- f2 knuckle: the spread link, 0.14 kg, spanning the 50 mm knuckle offset A1 -->
  <link name="f2_knuckle">
    <inertial>
      <origin xyz="0 0.025 0.01"/>
      <mass value="0.14"/>
      <inertia ixx="3.383e-05" iyy="1.139e-05" izz="3.589e-05" ixy="0" ixz="0" iyz="0"/>
    </inertial>
    <visual>
      <origin xyz="0 0.025 0.01"/>
      <geometry><box size="0.024 0.05 0.02"/></geometry>
      <material name="link"/>
    </visual>
    <collision>
      <origin xyz="0 0.025 0.01"/>
      <geometry><box size="0.024 0.05 0.02"/></geometry>
    </collision>
  </link>
  <!-- f2 flexion: 0 to 2.44 rad (140 degrees), A1 = 50 mm from the spread axis -->
  <joint name="f2_proximal" type="revolute">
    <parent link="f2_knuckle"/>
    <child link="f2_proximal_link"/>
    <origin xyz="0 0.05 0.02"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="2.44" effort="2.0" velocity="3.0"/>
  </joint>
  <!-- f2 proximal link: A2 = 70 mm, 0.06 kg -->
  <link name="f2_proximal_link">
    <inertial>
      <origin xyz="0 0 0.035"/>
      <mass value="0.06"/>
      <inertia ixx="2.612e-05" iyy="2.738e-05" izz="4.500e-06" ixy="0" ixz="0" iyz="0"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.035"/>
      <geometry><box size="0.024 0.018 0.07"/></geometry>
      <material name="link"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.035"/>
      <geometry><box size="0.024 0.018 0.07"/></geometry>
    </collision>
  </link>
  <!-- f2 distal: 0 to 0.84 rad (48 degrees) at the end of the 70 mm proximal link -->
  <joint name="f2_distal" type="revolute">
    <parent link="f2_proximal_link"/>
    <child link="f2_distal_link"/>
    <origin xyz="0 0 0.07"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="0.84" effort="1.0" velocity="3.0"/>
  </joint>
  <!-- f2 distal link: A3 = 56 mm to the fingertip, 0.04 kg, rubber pad -->
  <link name="f2_distal_link">
    <inertial>
      <origin xyz="0 0 0.028"/>
      <mass value="0.04"/>
      <inertia ixx="1.131e-05" iyy="1.207e-05" izz="2.467e-06" ixy="0" ixz="0" iyz="0"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.028"/>
      <geometry><box size="0.022 0.016 0.056"/></geometry>
      <material name="pad"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.028"/>
      <geometry><box size="0.022 0.016 0.056"/></geometry>
    </collision>
  </link>
  <!-- f3 (the thumb) has no spread joint: fixed at the palm centre, opposite fingers 1 and 2 -->
  <joint name="f3_fixed" type="fixed">
    <parent link="palm"/>
    <child link="f3_knuckle"/>
    <origin xyz="0 0 0"/>
  </joint>
  <!-- f3 knuckle: the spread link, 0.14 kg, spanning the 50 mm knuckle offset A1 -->
  <link name="f3_knuckle">
    <inertial>
      <origin xyz="0 -0.025 0.01"/>
      <mass value="0.14"/>
      <inertia ixx="3.383e-05" iyy="1.139e-05" izz="3.589e-05" ixy="0" ixz="0" iyz="0"/>
    </inertial>
    <visual>
      <origin xyz="0 -0.025 0.01"/>
      <geometry><box size="0.024 0.05 0.02"/></geometry>
      <material name="link"/>
    </visual>
    <collision>
      <origin xyz="0 -0.025 0.01"/>
      <geometry><box size="0.024 0.05 0.02"/></geometry>
    </collision>
  </link>
  <!-- f3 flexion: 0 to 2.44 rad (140 degrees), A1 = 50 mm from the spread axis -->
  <joint name="f3_proximal" type="revolute">
    <parent link="f3_knuckle"/>
    <child link="f3_proximal_link"/>
    <origin xyz="0 -0.05 0.02"/>
    <axis xyz="-1 0 0"/>
    <limit lower="0" upper="2.44" effort="2.0" velocity="3.0"/>
  </joint>
  <!-- f3 proximal link: A2 = 70 mm, 0.06 kg -->
  <link name="f3_proximal_link">
    <inertial>
      <origin xyz="0 0 0.035"/>
      <mass value="0.06"/>
      <inertia ixx="2.612e-05" iyy="2.738e-05" izz="4.500e-06" ixy="0" ixz="0" iyz="0"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.035"/>
      <geometry><box size="0.024 0.018 0.07"/></geometry>
      <material name="link"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.035"/>
      <geometry><box size="0.024 0.018 0.07"/></geometry>
    </collision>
  </link>
  <!-- f3 distal: 0 to 0.84 rad (48 degrees) at the end of the 70 mm proximal link -->
  <joint name="f3_distal" type="revolute">
    <parent link="f3_proximal_link"/>
    <child link="f3_distal_link"/>
    <origin xyz="0 0 0.07"/>
    <axis xyz="-1 0 0"/>
    <limit lower="0" upper="0.84" effort="1.0" velocity="3.0"/>
  </joint>
  <!-- f3 distal link: A3 = 56 mm to the fingertip, 0.04 kg, rubber pad -->
  <link name="f3_distal_link">
    <inertial>
      <origin xyz="0 0 0.028"/>
      <mass value="0.04"/>
      <inertia ixx="1.131e-05" iyy="1.207e-05" izz="2.467e-06" ixy="0" ixz="0" iyz="0"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.028"/>
      <geometry><box size="0.022 0.016 0.056"/></geometry>
      <material name="pad"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.028"/>
      <geometry><box size="0.022 0.016 0.056"/></geometry>
    </collision>
  </link>
</robot>
