<?xml version="1.0"?>
<!--
  Franka Emika Panda with the Franka Hand: kinematics only (no inertias, visuals or collision
  shapes), as used by tabula::kinematics. Source: Franka's published kinematics (Franka Control
  Interface documentation, "Robot and interface specifications": modified DH parameters and
  joint limits; franka_description for the hand's flange-to-TCP offset). Metres, radians.

  Craig's modified Denavit-Hartenberg, theta_i = joint angle q_i,
  T_i = Rx(alpha_i) Tx(a_i) Rz(q_i) Tz(d_i)   (KDL::Frame::DH_Craig1989(a, alpha, d, theta)):

     i        a_i       d_i      alpha_i   limits
     1        0         0.333    0         [-2.8973,  2.8973]
     2        0         0       -pi/2      [-1.7628,  1.7628]
     3        0         0.316    pi/2      [-2.8973,  2.8973]
     4        0.0825    0        pi/2      [-3.0718, -0.0698]
     5       -0.0825    0.384   -pi/2      [-2.8973,  2.8973]
     6        0         0        pi/2      [-0.0175,  3.7525]
     7        0.088     0        pi/2      [-2.8973,  2.8973]
     flange   0         0.107    0         (fixed)

  In URDF form (Rz(q) and Tz(d) commute): joint i turns about its own z and has the origin
  Rx(alpha_i) Tx(a_i) Tz(d_i), i.e. xyz = "a_i  -d_i sin(alpha_i)  d_i cos(alpha_i)",
  rpy = "alpha_i 0 0"; the flange row is the fixed joint to panda_link8.

  Hand: panda_hand is the flange rotated -pi/4 about z (as mounted); panda_hand_tcp is the
  tool centre 0.1034 beyond the flange along z. The hand's fingers close along panda_hand's
  y axis, while tabula's gripper frame G has x as the finger-closing axis (z = approach), so
  the link "tool" is panda_hand_tcp rotated +pi/2 about z: tool x = tcp y, tool y = -tcp x,
  tool z = tcp z.

  The base frame panda_link0 is placed at the scene's robot.base. effort (N m) and velocity
  (rad/s) are Franka's published maxima; tabula does not use them.
-->
<robot name="panda">
  <link name="panda_link0"/>
  <link name="panda_link1"/>
  <link name="panda_link2"/>
  <link name="panda_link3"/>
  <link name="panda_link4"/>
  <link name="panda_link5"/>
  <link name="panda_link6"/>
  <link name="panda_link7"/>
  <link name="panda_link8"/>
  <link name="panda_hand"/>
  <link name="panda_hand_tcp"/>
  <link name="tool"/>

  <!-- row 1: a = 0, d = 0.333, alpha = 0 -->
  <joint name="panda_joint1" type="revolute">
    <parent link="panda_link0"/>
    <child link="panda_link1"/>
    <origin xyz="0 0 0.333" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" effort="87" velocity="2.1750"/>
  </joint>
  <!-- row 2: a = 0, d = 0, alpha = -pi/2 -->
  <joint name="panda_joint2" type="revolute">
    <parent link="panda_link1"/>
    <child link="panda_link2"/>
    <origin xyz="0 0 0" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.7628" upper="1.7628" effort="87" velocity="2.1750"/>
  </joint>
  <!-- row 3: a = 0, d = 0.316, alpha = pi/2 -->
  <joint name="panda_joint3" type="revolute">
    <parent link="panda_link2"/>
    <child link="panda_link3"/>
    <origin xyz="0 -0.316 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" effort="87" velocity="2.1750"/>
  </joint>
  <!-- row 4: a = 0.0825, d = 0, alpha = pi/2 -->
  <joint name="panda_joint4" type="revolute">
    <parent link="panda_link3"/>
    <child link="panda_link4"/>
    <origin xyz="0.0825 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.0718" upper="-0.0698" effort="87" velocity="2.1750"/>
  </joint>
  <!-- row 5: a = -0.0825, d = 0.384, alpha = -pi/2 -->
  <joint name="panda_joint5" type="revolute">
    <parent link="panda_link4"/>
    <child link="panda_link5"/>
    <origin xyz="-0.0825 0.384 0" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" effort="12" velocity="2.6100"/>
  </joint>
  <!-- row 6: a = 0, d = 0, alpha = pi/2 -->
  <joint name="panda_joint6" type="revolute">
    <parent link="panda_link5"/>
    <child link="panda_link6"/>
    <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.0175" upper="3.7525" effort="12" velocity="2.6100"/>
  </joint>
  <!-- row 7: a = 0.088, d = 0, alpha = pi/2 -->
  <joint name="panda_joint7" type="revolute">
    <parent link="panda_link6"/>
    <child link="panda_link7"/>
    <origin xyz="0.088 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" effort="12" velocity="2.6100"/>
  </joint>
  <!-- flange row: a = 0, d = 0.107, alpha = 0 -->
  <joint name="panda_joint8" type="fixed">
    <parent link="panda_link7"/>
    <child link="panda_link8"/>
    <origin xyz="0 0 0.107" rpy="0 0 0"/>
  </joint>
  <!-- The hand is mounted rotated -pi/4 about the flange's z. -->
  <joint name="panda_hand_joint" type="fixed">
    <parent link="panda_link8"/>
    <child link="panda_hand"/>
    <origin xyz="0 0 0" rpy="0 0 -0.7853981633974483"/>
  </joint>
  <!-- Tool centre point: 0.1034 beyond the flange, between the fingertips. -->
  <joint name="panda_hand_tcp_joint" type="fixed">
    <parent link="panda_hand"/>
    <child link="panda_hand_tcp"/>
    <origin xyz="0 0 0.1034" rpy="0 0 0"/>
  </joint>
  <!-- tabula's gripper frame G: x = finger-closing axis = the tcp's y, so +pi/2 about z. -->
  <joint name="panda_tool_joint" type="fixed">
    <parent link="panda_hand_tcp"/>
    <child link="tool"/>
    <origin xyz="0 0 0" rpy="0 0 1.5707963267948966"/>
  </joint>
</robot>
