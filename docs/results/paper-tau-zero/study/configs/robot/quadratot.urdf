<?xml version="1.0"?>
<!--
  Quadratot (J. C. Zagal's "Trepen", Cornell CCSL, 2010), 9 x Dynamixel AX-12A, as modelled by taugait.
  Numbers marked [P] published, [C] read from CAD/code, [E] estimated.
  Frame: origin on the midline (twist) axis at the top of the body; x along that axis, pointing into
  half A (battery half, legs 0 and 1); y along the seam between the halves; z up.
  Zero pose (all joints 0): upper legs horizontal, pointing out at +-45/+-135 degrees in plan, lower
  legs vertical, feet down: the robot stands. Positive hip and knee angles raise the leg.
  Joint order = servo IDs: [hip, knee] of upper_left (0, 1), lower_left (2, 3), lower_right (4, 5),
  upper_right (6, 7), then midline (8). Limits +-60 deg (legs) and +-23 deg (midline) are the
  paper's (Silva's V-REP model) [C]. Effort 1.5 N m and velocity 6.18 rad/s: AX-12A at 12 V [P].
  Collision shapes are boxes with sphere feet (simple, cheap); inertias are solid boxes [E]. The shank
  box ends 3.5 cm above the foot's lowest point, beyond Bullet's 2 cm contact-breaking distance, so a
  standing foot makes one contact, not five (a 2x cheaper physics step).
  Total mass 0.485 + 0.530 + 4 x (0.100 + 0.117) = 1.883 kg [P: 1.88 kg].
-->
<robot name="quadratot">
  <!-- Half A: batteries 2 x 140 g, the midline servo, printed part and wiring [P]/[E]; 110 x 189 x 95 mm [C] -->
  <link name="torso_a">
    <inertial>
      <origin xyz="0.0550 0.0000 -0.0475" rpy="0 0 0"/>
      <mass value="0.485"/>
      <inertia ixx="1.808484e-03" ixy="0" ixz="0" iyy="8.538021e-04" iyz="0" izz="1.932765e-03"/>
    </inertial>
    <collision>
      <origin xyz="0.0550 0.0000 -0.0475" rpy="0 0 0"/>
      <geometry><box size="0.1100 0.1890 0.0950"/></geometry>
    </collision>
  </link>
  <!-- Half B: FitPC2 370 g, printed part and wiring [P]/[E]; 105 x 189 x 95 mm [C] -->
  <link name="torso_b">
    <inertial>
      <origin xyz="-0.0525 0.0000 -0.0475" rpy="0 0 0"/>
      <mass value="0.53"/>
      <inertia ixx="1.976282e-03" ixy="0" ixz="0" iyy="8.855417e-04" iyz="0" izz="2.064615e-03"/>
    </inertial>
    <collision>
      <origin xyz="-0.0525 0.0000 -0.0475" rpy="0 0 0"/>
      <geometry><box size="0.1050 0.1890 0.0950"/></geometry>
    </collision>
  </link>
  <joint name="midline" type="revolute">
    <!-- The twist between the halves, about the body's long axis (x) [C]. -->
    <parent link="torso_a"/>
    <child link="torso_b"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.401426" upper="0.401426" effort="1.5" velocity="6.18"/>
  </joint>
  <!-- upper_left leg, upper segment: hip to knee 10.0 cm [C]; servo 54.6 g + ~45 g plastic and horn [E] -->
  <link name="upper_left_upper">
    <inertial>
      <origin xyz="0.0500 0.0000 0.0000" rpy="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="2.936667e-05" ixy="0" ixz="0" iyy="1.041667e-04" iyz="0" izz="9.186667e-05"/>
    </inertial>
    <collision>
      <origin xyz="0.0500 0.0000 0.0000" rpy="0 0 0"/>
      <geometry><box size="0.1000 0.0320 0.0500"/></geometry>
    </collision>
  </link>
  <!-- upper_left leg, lower segment: knee to foot tip 13 cm [C]; servo + ~42 g plastic + 10 g sock [E]; sphere foot -->
  <link name="upper_left_lower">
    <inertial>
      <origin xyz="0.0000 0.0000 -0.0600" rpy="0 0 0"/>
      <mass value="0.117"/>
      <inertia ixx="1.747590e-04" ixy="0" ixz="0" iyy="1.747590e-04" iyz="0" izz="1.996800e-05"/>
    </inertial>
    <collision>
      <origin xyz="0.0000 0.0000 -0.0475" rpy="0 0 0"/>
      <geometry><box size="0.0300 0.0300 0.0950"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.0000 0.0000 -0.1180" rpy="0 0 0"/>
      <geometry><sphere radius="0.0120"/></geometry>
    </collision>
  </link>
  <joint name="upper_left_hip" type="revolute">
    <!-- Hip (inner joint) at (0.064, 0.07, -0.055) m [C], leg heading 45 deg in plan. -->
    <parent link="torso_a"/>
    <child link="upper_left_upper"/>
    <origin xyz="0.064 0.07 -0.055" rpy="0 0 0.785398"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-1.047198" upper="1.047198" effort="1.5" velocity="6.18"/>
  </joint>
  <joint name="upper_left_knee" type="revolute">
    <!-- Knee (outer joint), 10 cm out along the leg [C]. -->
    <parent link="upper_left_upper"/>
    <child link="upper_left_lower"/>
    <origin xyz="0.100 0 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-1.047198" upper="1.047198" effort="1.5" velocity="6.18"/>
  </joint>
  <!-- lower_left leg, upper segment: hip to knee 10.0 cm [C]; servo 54.6 g + ~45 g plastic and horn [E] -->
  <link name="lower_left_upper">
    <inertial>
      <origin xyz="0.0500 0.0000 0.0000" rpy="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="2.936667e-05" ixy="0" ixz="0" iyy="1.041667e-04" iyz="0" izz="9.186667e-05"/>
    </inertial>
    <collision>
      <origin xyz="0.0500 0.0000 0.0000" rpy="0 0 0"/>
      <geometry><box size="0.1000 0.0320 0.0500"/></geometry>
    </collision>
  </link>
  <!-- lower_left leg, lower segment: knee to foot tip 13 cm [C]; servo + ~42 g plastic + 10 g sock [E]; sphere foot -->
  <link name="lower_left_lower">
    <inertial>
      <origin xyz="0.0000 0.0000 -0.0600" rpy="0 0 0"/>
      <mass value="0.117"/>
      <inertia ixx="1.747590e-04" ixy="0" ixz="0" iyy="1.747590e-04" iyz="0" izz="1.996800e-05"/>
    </inertial>
    <collision>
      <origin xyz="0.0000 0.0000 -0.0475" rpy="0 0 0"/>
      <geometry><box size="0.0300 0.0300 0.0950"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.0000 0.0000 -0.1180" rpy="0 0 0"/>
      <geometry><sphere radius="0.0120"/></geometry>
    </collision>
  </link>
  <joint name="lower_left_hip" type="revolute">
    <!-- Hip (inner joint) at (0.064, -0.07, -0.055) m [C], leg heading -45 deg in plan. -->
    <parent link="torso_a"/>
    <child link="lower_left_upper"/>
    <origin xyz="0.064 -0.07 -0.055" rpy="0 0 -0.785398"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-1.047198" upper="1.047198" effort="1.5" velocity="6.18"/>
  </joint>
  <joint name="lower_left_knee" type="revolute">
    <!-- Knee (outer joint), 10 cm out along the leg [C]. -->
    <parent link="lower_left_upper"/>
    <child link="lower_left_lower"/>
    <origin xyz="0.100 0 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-1.047198" upper="1.047198" effort="1.5" velocity="6.18"/>
  </joint>
  <!-- lower_right leg, upper segment: hip to knee 10.0 cm [C]; servo 54.6 g + ~45 g plastic and horn [E] -->
  <link name="lower_right_upper">
    <inertial>
      <origin xyz="0.0500 0.0000 0.0000" rpy="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="2.936667e-05" ixy="0" ixz="0" iyy="1.041667e-04" iyz="0" izz="9.186667e-05"/>
    </inertial>
    <collision>
      <origin xyz="0.0500 0.0000 0.0000" rpy="0 0 0"/>
      <geometry><box size="0.1000 0.0320 0.0500"/></geometry>
    </collision>
  </link>
  <!-- lower_right leg, lower segment: knee to foot tip 13 cm [C]; servo + ~42 g plastic + 10 g sock [E]; sphere foot -->
  <link name="lower_right_lower">
    <inertial>
      <origin xyz="0.0000 0.0000 -0.0600" rpy="0 0 0"/>
      <mass value="0.117"/>
      <inertia ixx="1.747590e-04" ixy="0" ixz="0" iyy="1.747590e-04" iyz="0" izz="1.996800e-05"/>
    </inertial>
    <collision>
      <origin xyz="0.0000 0.0000 -0.0475" rpy="0 0 0"/>
      <geometry><box size="0.0300 0.0300 0.0950"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.0000 0.0000 -0.1180" rpy="0 0 0"/>
      <geometry><sphere radius="0.0120"/></geometry>
    </collision>
  </link>
  <joint name="lower_right_hip" type="revolute">
    <!-- Hip (inner joint) at (-0.064, -0.07, -0.055) m [C], leg heading -135 deg in plan. -->
    <parent link="torso_b"/>
    <child link="lower_right_upper"/>
    <origin xyz="-0.064 -0.07 -0.055" rpy="0 0 -2.356194"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-1.047198" upper="1.047198" effort="1.5" velocity="6.18"/>
  </joint>
  <joint name="lower_right_knee" type="revolute">
    <!-- Knee (outer joint), 10 cm out along the leg [C]. -->
    <parent link="lower_right_upper"/>
    <child link="lower_right_lower"/>
    <origin xyz="0.100 0 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-1.047198" upper="1.047198" effort="1.5" velocity="6.18"/>
  </joint>
  <!-- upper_right leg, upper segment: hip to knee 10.0 cm [C]; servo 54.6 g + ~45 g plastic and horn [E] -->
  <link name="upper_right_upper">
    <inertial>
      <origin xyz="0.0500 0.0000 0.0000" rpy="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="2.936667e-05" ixy="0" ixz="0" iyy="1.041667e-04" iyz="0" izz="9.186667e-05"/>
    </inertial>
    <collision>
      <origin xyz="0.0500 0.0000 0.0000" rpy="0 0 0"/>
      <geometry><box size="0.1000 0.0320 0.0500"/></geometry>
    </collision>
  </link>
  <!-- upper_right leg, lower segment: knee to foot tip 13 cm [C]; servo + ~42 g plastic + 10 g sock [E]; sphere foot -->
  <link name="upper_right_lower">
    <inertial>
      <origin xyz="0.0000 0.0000 -0.0600" rpy="0 0 0"/>
      <mass value="0.117"/>
      <inertia ixx="1.747590e-04" ixy="0" ixz="0" iyy="1.747590e-04" iyz="0" izz="1.996800e-05"/>
    </inertial>
    <collision>
      <origin xyz="0.0000 0.0000 -0.0475" rpy="0 0 0"/>
      <geometry><box size="0.0300 0.0300 0.0950"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.0000 0.0000 -0.1180" rpy="0 0 0"/>
      <geometry><sphere radius="0.0120"/></geometry>
    </collision>
  </link>
  <joint name="upper_right_hip" type="revolute">
    <!-- Hip (inner joint) at (-0.064, 0.07, -0.055) m [C], leg heading 135 deg in plan. -->
    <parent link="torso_b"/>
    <child link="upper_right_upper"/>
    <origin xyz="-0.064 0.07 -0.055" rpy="0 0 2.356194"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-1.047198" upper="1.047198" effort="1.5" velocity="6.18"/>
  </joint>
  <joint name="upper_right_knee" type="revolute">
    <!-- Knee (outer joint), 10 cm out along the leg [C]. -->
    <parent link="upper_right_upper"/>
    <child link="upper_right_lower"/>
    <origin xyz="0.100 0 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-1.047198" upper="1.047198" effort="1.5" velocity="6.18"/>
  </joint>
</robot>
