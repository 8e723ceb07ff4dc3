<?xml version="1.0"?>
<!--
  A generic parallel-jaw gripper: matgrasp's own, to show that any URDF hand with primitive
  collision shapes, a gcp frame and the open-at-0 / +q-closes convention works, not only the
  ARMAR-IIIb hand. Units: metres, radians. Dimensions are made up, of the size of common
  two-finger grippers (80 mm stroke).

  Hand frame as in docs/conventions.md: +z toward the fingertips (approach), the jaws close along x,
  +y across the jaw faces. One DoF: finger_left slides toward -x by q in 0..0.04 m;
  finger_right mimics it (multiplier 1) on the mirrored axis, so the jaws stay symmetric.
  At q = 0 the inner faces are 90 mm apart, at q = 0.04 m 10 mm apart.
-->
<robot name="parallel_jaw">

  <link name="hand_base">
    <!-- gripper body: 120 (x) x 40 (y) x 40 (z) mm, from the flange (z = 0) to z = 40 mm -->
    <collision>
      <origin xyz="0 0 0.020" rpy="0 0 0"/>
      <geometry><box size="0.120 0.040 0.040"/></geometry>
    </collision>
  </link>

  <!-- Each finger: 10 (x) x 20 (y) x 50 (z) mm, inner face at the link origin's x. -->
  <link name="finger_left">
    <collision>
      <origin xyz="0.005 0 0.025" rpy="0 0 0"/>
      <geometry><box size="0.010 0.020 0.050"/></geometry>
    </collision>
  </link>
  <joint name="finger_left" type="prismatic">
    <parent link="hand_base"/>
    <child link="finger_left"/>
    <origin xyz="0.045 0 0.040" rpy="0 0 0"/>
    <axis xyz="-1 0 0"/>
    <limit lower="0" upper="0.040" effort="20" velocity="0.1"/>
  </joint>

  <link name="finger_right">
    <collision>
      <origin xyz="-0.005 0 0.025" rpy="0 0 0"/>
      <geometry><box size="0.010 0.020 0.050"/></geometry>
    </collision>
  </link>
  <joint name="finger_right" type="prismatic">
    <parent link="hand_base"/>
    <child link="finger_right"/>
    <origin xyz="-0.045 0 0.040" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="0.040" effort="20" velocity="0.1"/>
    <mimic joint="finger_left" multiplier="1" offset="0"/>
  </joint>

  <!-- Grasp centre point between the jaw pads, z axis along the approach direction. -->
  <link name="gcp"/>
  <joint name="gcp_fixed" type="fixed">
    <parent link="hand_base"/>
    <child link="gcp"/>
    <origin xyz="0 0 0.070" rpy="0 0 0"/>
  </joint>
  <!-- Tool centre point at the fingertips. -->
  <link name="tcp"/>
  <joint name="tcp_fixed" type="fixed">
    <parent link="hand_base"/>
    <child link="tcp"/>
    <origin xyz="0 0 0.090" rpy="0 0 0"/>
  </joint>

</robot>
