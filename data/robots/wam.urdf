<?xml version="1.0"?>
<!--
  Barrett WAM, 7 DOF: kinematics only (no inertias, visuals or collision shapes), as used by
  tabula::kinematics. Source: the original implementation's kinematic facts
  (shared/original-implementation.md, "Robot: Barrett WAM, 7 DOF"). Metres, radians.

  Standard Denavit-Hartenberg, theta_i = joint angle q_i,
  T_i = Rz(q_i) Tz(d_i) Tx(a_i) Rx(alpha_i)   (KDL::Frame::DH(a, alpha, d, theta)):

     i   alpha_i    a_i      d_i     limits
     1   -pi/2      0        0       [-2.6,  2.6]
     2    pi/2      0        0       [-2.0,  2.0]
     3   -pi/2      0.045    0.55    [-2.8,  2.8]
     4    pi/2     -0.045    0       [-0.9,  3.1]
     5   -pi/2      0        0.3     [-4.76, 1.24]
     6    pi/2      0        0       [-1.6,  1.6]
     7    0         0        0.06    [-2.2,  2.2]

  In URDF form: joint 1 has the identity origin, every joint turns about its own z, and the
  constant part Tz(d_i) Tx(a_i) Rx(alpha_i) of row i is the origin of joint i+1
  (xyz = "a_i 0 d_i", rpy = "alpha_i 0 0"); the constant part of row 7 is the fixed joint to
  wam_flange. The link "tool" is the tool centre 0.115 beyond the flange along its z (the
  simulated gripper of the original; the real one was 0.095).

  Tool frame = tabula's gripper frame G: z out of the flange (approach), x the finger-closing
  axis. For the WAM the flange's own x is taken as the closing axis (the gripper is mounted so).

  The base frame wam_base is placed at the scene's robot.base. effort and velocity limits are
  required by URDF but not used by tabula (kinematics only), so they are left at 0.
-->
<robot name="wam">
  <link name="wam_base"/>
  <link name="wam_link1"/>
  <link name="wam_link2"/>
  <link name="wam_link3"/>
  <link name="wam_link4"/>
  <link name="wam_link5"/>
  <link name="wam_link6"/>
  <link name="wam_link7"/>
  <link name="wam_flange"/>
  <link name="tool"/>

  <joint name="wam_j1" type="revolute">
    <parent link="wam_base"/>
    <child link="wam_link1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.6" upper="2.6" effort="0" velocity="0"/>
  </joint>
  <!-- DH row 1: alpha = -pi/2, a = 0, d = 0 -->
  <joint name="wam_j2" type="revolute">
    <parent link="wam_link1"/>
    <child link="wam_link2"/>
    <origin xyz="0 0 0" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.0" upper="2.0" effort="0" velocity="0"/>
  </joint>
  <!-- DH row 2: alpha = pi/2, a = 0, d = 0 -->
  <joint name="wam_j3" type="revolute">
    <parent link="wam_link2"/>
    <child link="wam_link3"/>
    <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8" upper="2.8" effort="0" velocity="0"/>
  </joint>
  <!-- DH row 3: alpha = -pi/2, a = 0.045, d = 0.55 -->
  <joint name="wam_j4" type="revolute">
    <parent link="wam_link3"/>
    <child link="wam_link4"/>
    <origin xyz="0.045 0 0.55" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.9" upper="3.1" effort="0" velocity="0"/>
  </joint>
  <!-- DH row 4: alpha = pi/2, a = -0.045, d = 0 -->
  <joint name="wam_j5" type="revolute">
    <parent link="wam_link4"/>
    <child link="wam_link5"/>
    <origin xyz="-0.045 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-4.76" upper="1.24" effort="0" velocity="0"/>
  </joint>
  <!-- DH row 5: alpha = -pi/2, a = 0, d = 0.3 -->
  <joint name="wam_j6" type="revolute">
    <parent link="wam_link5"/>
    <child link="wam_link6"/>
    <origin xyz="0 0 0.3" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.6" upper="1.6" effort="0" velocity="0"/>
  </joint>
  <!-- DH row 6: alpha = pi/2, a = 0, d = 0 -->
  <joint name="wam_j7" type="revolute">
    <parent link="wam_link6"/>
    <child link="wam_link7"/>
    <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.2" upper="2.2" effort="0" velocity="0"/>
  </joint>
  <!-- DH row 7: alpha = 0, a = 0, d = 0.06 -->
  <joint name="wam_flange_joint" type="fixed">
    <parent link="wam_link7"/>
    <child link="wam_flange"/>
    <origin xyz="0 0 0.06" rpy="0 0 0"/>
  </joint>
  <!-- Tool centre: 0.115 beyond the flange along z, same orientation. -->
  <joint name="wam_tool_joint" type="fixed">
    <parent link="wam_flange"/>
    <child link="tool"/>
    <origin xyz="0 0 0.115" rpy="0 0 0"/>
  </joint>
</robot>
