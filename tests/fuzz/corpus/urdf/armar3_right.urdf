<?xml version="1.0"?>
<!--
  ARMAR-IIIb right hand: matgrasp's own model, written from the numbers in
  docs/armar3-hand.md (numbers read from the public Simox ArmarIII model).
  No file of Simox was copied. Units: metres, radians.

  Frames. The root link hand_base is the wrist centre (where the two wrist axes meet).
  +z points toward the fingertips (approach), -x is the palm side (the thumb sits there and the
  fingers flex toward it), +y runs from index toward pinky. Every link keeps this orientation
  at the zero pose, so all joint origins below are plain translations, as in the facts file.

  Motion convention (matgrasp's HandModel relies on it): q = 0 is the open hand and +q closes.
  Fingers turn about -y, so +q swings their +z toward -x (toward the palm); the thumb turns
  about +y, so +q swings its -x toward +z (toward the fingers).

  Limits. The facts file's model limits (0..180 deg per finger joint) look like simulation
  placeholders; we choose the human-like 0..90 deg per finger joint [E]. The palm flexion
  keeps the model's +-90 deg.

  Degrees of freedom: 8, as on the real hand (paper, Sec. III): palm flexion; thumb J0, J1;
  index J0, J1; middle J0, J1; one DoF for ring + pinky. That DoF is the ring_j0 joint; ring_j1,
  pinky_j0 and pinky_j1 follow it through <mimic>. The only hint at the coupling ratio is the
  precision preshape (ring/pinky J0 = 1 rad, J1 = 2 rad): a linear coupling that is open (0) at
  0 and passes through that preshape has J1 = 2 x J0, so the J1 multipliers are 2 and pinky J0
  follows ring J0 one to one. Because J1 = 2 x J0 and J1 may only reach 90 deg, ring_j0 is
  limited to 0..45 deg (HandModel also derives this narrowing from the mimic limits).

  Collision geometry: boxes sized from the facts file's link hull table (length x width x
  thickness). URDF has no capsule; boxes match the hull boxes best. Where a box sits inside its
  link is an estimate [E]: the facts give only the hull sizes, joint positions and tip
  distances. Proximal links are centred between their joints (the 44.7 mm hull overlaps the
  40.2 mm joint spacing by 2.25 mm at each end); distal links end at the fingertip distance
  given in the facts (58.8 mm index/middle, 51.3 ring, 43.8 pinky; the thumb is taken to be as
  the index [E]). Finger and thumb boxes are centred on their joint axis in thickness.

  Effort and velocity limits are placeholders (URDF requires them; the facts file says the
  model's velocities are placeholders too; the fingers are pneumatic).
-->
<robot name="armar3_right_hand">

  <link name="hand_base"/>

  <!-- palm 1 (fixed) at (0, 0, 36) mm. Hull 73 (x) x 92 (y) x 46 (z) mm including the thumb
       base [F]. Placement [E]: x from -50 mm (just past thumb J0 at x = -48.9) to +23 mm,
       y centred on the finger row (index y = -13.5 to pinky y = 59.5, mid 23 mm), z centred
       on the frame (13..59 mm, below the flexion joint at 65.25 mm). -->
  <link name="palm">
    <collision>
      <origin xyz="-0.0135 0.023 0" rpy="0 0 0"/>
      <geometry><box size="0.073 0.092 0.046"/></geometry>
    </collision>
  </link>
  <joint name="palm_fixed" type="fixed">
    <parent link="hand_base"/>
    <child link="palm"/>
    <origin xyz="0 0 0.036" rpy="0 0 0"/>
  </joint>

  <!-- palm 2 (palm flexion) at (-8.7, -13.5, 65.25) mm, axis -y, +-90 deg [F]; carries the four
       fingers. Plate 6.6 (x) x 90 (y) x 45.5 (z) mm [F], placed [E] centred on the finger row in
       y (23 mm absolute = +36.5 mm from this joint) and starting at the joint in z. -->
  <link name="finger_plate">
    <collision>
      <origin xyz="0 0.0365 0.02275" rpy="0 0 0"/>
      <geometry><box size="0.0066 0.090 0.0455"/></geometry>
    </collision>
  </link>
  <joint name="palm_flexion" type="revolute">
    <parent link="palm"/>
    <child link="finger_plate"/>
    <!-- (-8.7, -13.5, 65.25) mm minus the palm frame at (0, 0, 36) mm -->
    <origin xyz="-0.0087 -0.0135 0.02925" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-1.5707963267948966" upper="1.5707963267948966" effort="1" velocity="1"/>
  </joint>

  <!-- Thumb J0 at (-48.9, 0, 65.25) mm, axis +y [F]. Its proximal link (44.7 x 10 x 6 mm [F])
       points along -x at q = 0; J1 sits 40.2 mm further along -x [F]. -->
  <link name="thumb_proximal">
    <collision>
      <origin xyz="-0.0201 0 0" rpy="0 0 0"/>
      <geometry><box size="0.0447 0.010 0.006"/></geometry>
    </collision>
  </link>
  <joint name="thumb_j0" type="revolute">
    <parent link="palm"/>
    <child link="thumb_proximal"/>
    <!-- (-48.9, 0, 65.25) mm minus the palm frame at (0, 0, 36) mm -->
    <origin xyz="-0.0489 0 0.02925" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="1.5707963267948966" effort="1" velocity="1"/>
  </joint>

  <!-- Thumb distal 61.3 x 20 x 17 mm [F]; tip 58.8 mm past J1 as on the index [E]. -->
  <link name="thumb_distal">
    <collision>
      <origin xyz="-0.02815 0 0" rpy="0 0 0"/>
      <geometry><box size="0.0613 0.020 0.017"/></geometry>
    </collision>
  </link>
  <joint name="thumb_j1" type="revolute">
    <parent link="thumb_proximal"/>
    <child link="thumb_distal"/>
    <origin xyz="-0.0402 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="1.5707963267948966" effort="1" velocity="1"/>
  </joint>
  <link name="thumb_tip"/>
  <joint name="thumb_tip_fixed" type="fixed">
    <parent link="thumb_distal"/>
    <child link="thumb_tip"/>
    <origin xyz="-0.0588 0 0" rpy="0 0 0"/>
  </joint>

  <!-- Index J0 at (-8.7, -13.5, 105.45) mm = finger plate + 40.2 mm in z; J1 +40.2 mm in z;
       proximal 44.7 x 10 x 6 mm, distal 61.3 x 20 x 17 mm, tip 58.8 mm past J1 [F].
       The open fingertip is then at z = 204.45 mm, ~205 mm from the wrist centre
       (facts: ~204 mm). -->
  <link name="index_proximal">
    <collision>
      <origin xyz="0 0 0.0201" rpy="0 0 0"/>
      <geometry><box size="0.006 0.010 0.0447"/></geometry>
    </collision>
  </link>
  <joint name="index_j0" type="revolute">
    <parent link="finger_plate"/>
    <child link="index_proximal"/>
    <origin xyz="0 0 0.0402" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0" upper="1.5707963267948966" effort="1" velocity="1"/>
  </joint>
  <link name="index_distal">
    <collision>
      <!-- spans -2.5 .. 58.8 mm from J1 -->
      <origin xyz="0 0 0.02815" rpy="0 0 0"/>
      <geometry><box size="0.017 0.020 0.0613"/></geometry>
    </collision>
  </link>
  <joint name="index_j1" type="revolute">
    <parent link="index_proximal"/>
    <child link="index_distal"/>
    <origin xyz="0 0 0.0402" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0" upper="1.5707963267948966" effort="1" velocity="1"/>
  </joint>
  <link name="index_tip"/>
  <joint name="index_tip_fixed" type="fixed">
    <parent link="index_distal"/>
    <child link="index_tip"/>
    <origin xyz="0 0 0.0588" rpy="0 0 0"/>
  </joint>

  <!-- Middle J0 at (-8.7, 13.5, 105.65) mm = finger plate + (0, 27, 40.4) mm; links as the
       index [F]. -->
  <link name="middle_proximal">
    <collision>
      <origin xyz="0 0 0.0201" rpy="0 0 0"/>
      <geometry><box size="0.006 0.010 0.0447"/></geometry>
    </collision>
  </link>
  <joint name="middle_j0" type="revolute">
    <parent link="finger_plate"/>
    <child link="middle_proximal"/>
    <origin xyz="0 0.027 0.0404" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0" upper="1.5707963267948966" effort="1" velocity="1"/>
  </joint>
  <link name="middle_distal">
    <collision>
      <origin xyz="0 0 0.02815" rpy="0 0 0"/>
      <geometry><box size="0.017 0.020 0.0613"/></geometry>
    </collision>
  </link>
  <joint name="middle_j1" type="revolute">
    <parent link="middle_proximal"/>
    <child link="middle_distal"/>
    <origin xyz="0 0 0.0402" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0" upper="1.5707963267948966" effort="1" velocity="1"/>
  </joint>
  <link name="middle_tip"/>
  <joint name="middle_tip_fixed" type="fixed">
    <parent link="middle_distal"/>
    <child link="middle_tip"/>
    <origin xyz="0 0 0.0588" rpy="0 0 0"/>
  </joint>

  <!-- Ring J0 at (-8.7, 37.5, 105.65) mm = finger plate + (0, 51, 40.4) mm [F]. ring_j0 is the
       one ring + pinky DoF; limited to 0..45 deg so that ring_j1 = pinky_j1 = 2 x ring_j0 stays
       within 0..90 deg (see the header comment). Distal 53.8 mm long, tip 51.3 mm past J1 [F];
       its width and thickness are taken as the index's [E]. -->
  <link name="ring_proximal">
    <collision>
      <origin xyz="0 0 0.0201" rpy="0 0 0"/>
      <geometry><box size="0.006 0.010 0.0447"/></geometry>
    </collision>
  </link>
  <joint name="ring_j0" type="revolute">
    <parent link="finger_plate"/>
    <child link="ring_proximal"/>
    <origin xyz="0 0.051 0.0404" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0" upper="0.7853981633974483" effort="1" velocity="1"/>
  </joint>
  <link name="ring_distal">
    <collision>
      <!-- spans -2.5 .. 51.3 mm from J1 -->
      <origin xyz="0 0 0.0244" rpy="0 0 0"/>
      <geometry><box size="0.017 0.020 0.0538"/></geometry>
    </collision>
  </link>
  <joint name="ring_j1" type="revolute">
    <parent link="ring_proximal"/>
    <child link="ring_distal"/>
    <origin xyz="0 0 0.0402" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0" upper="1.5707963267948966" effort="1" velocity="1"/>
    <mimic joint="ring_j0" multiplier="2" offset="0"/>
  </joint>
  <link name="ring_tip"/>
  <joint name="ring_tip_fixed" type="fixed">
    <parent link="ring_distal"/>
    <child link="ring_tip"/>
    <origin xyz="0 0 0.0513" rpy="0 0 0"/>
  </joint>

  <!-- Pinky J0 at (-8.7, 59.5, 105.65) mm = finger plate + (0, 73, 40.4) mm [F]; both pinky
       joints follow ring_j0 (multipliers 1 and 2). Distal 49.2 mm long, tip 43.8 mm past J1
       [F]; width and thickness as the index's [E]. -->
  <link name="pinky_proximal">
    <collision>
      <origin xyz="0 0 0.0201" rpy="0 0 0"/>
      <geometry><box size="0.006 0.010 0.0447"/></geometry>
    </collision>
  </link>
  <joint name="pinky_j0" type="revolute">
    <parent link="finger_plate"/>
    <child link="pinky_proximal"/>
    <origin xyz="0 0.073 0.0404" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0" upper="1.5707963267948966" effort="1" velocity="1"/>
    <mimic joint="ring_j0" multiplier="1" offset="0"/>
  </joint>
  <link name="pinky_distal">
    <collision>
      <!-- spans -5.4 .. 43.8 mm from J1 -->
      <origin xyz="0 0 0.0192" rpy="0 0 0"/>
      <geometry><box size="0.017 0.020 0.0492"/></geometry>
    </collision>
  </link>
  <joint name="pinky_j1" type="revolute">
    <parent link="pinky_proximal"/>
    <child link="pinky_distal"/>
    <origin xyz="0 0 0.0402" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0" upper="1.5707963267948966" effort="1" velocity="1"/>
    <mimic joint="ring_j0" multiplier="2" offset="0"/>
  </joint>
  <link name="pinky_tip"/>
  <joint name="pinky_tip_fixed" type="fixed">
    <parent link="pinky_distal"/>
    <child link="pinky_tip"/>
    <origin xyz="0 0 0.0438" rpy="0 0 0"/>
  </joint>

  <!-- Frames in the hand base frame [F]. TCP: the IK tip of the arm chains, no rotation.
       GCP (grasp centre point): pitch -45 deg, so its z axis, which Simox aligns with the
       approach direction into the object, is (-0.707, 0, 0.707). -->
  <link name="tcp"/>
  <joint name="tcp_fixed" type="fixed">
    <parent link="hand_base"/>
    <child link="tcp"/>
    <origin xyz="0 0 0.130" rpy="0 0 0"/>
  </joint>
  <link name="gcp"/>
  <joint name="gcp_fixed" type="fixed">
    <parent link="hand_base"/>
    <child link="gcp"/>
    <origin xyz="-0.040 0.020 0.090" rpy="0 -0.7853981633974483 0"/>
  </joint>
  <link name="tcp_power"/>
  <joint name="tcp_power_fixed" type="fixed">
    <parent link="hand_base"/>
    <child link="tcp_power"/>
    <origin xyz="-0.050 0.016 0.115" rpy="0 -0.7853981633974483 0"/>
  </joint>
  <link name="tcp_precision"/>
  <joint name="tcp_precision_fixed" type="fixed">
    <parent link="hand_base"/>
    <child link="tcp_precision"/>
    <origin xyz="-0.084 0 0.144" rpy="0 -0.7853981633974483 0"/>
  </joint>

</robot>
