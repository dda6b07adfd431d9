<?xml version="1.0"?>
<!--
  A two-joint arm named like the Panda, for lesplan's tests of MotionBenchMaker-style problems:
  panda_joint1 and panda_joint2 turn about z in the plane z = 0.1; the hand and the fingers are
  attached by fixed joints (panda_finger_joint1, panda_finger_joint2), as in VAMP's Panda URDFs,
  while the problems' start states give values for the fingers. Boxes only, no meshes.
-->
<robot name="panda">
  <link name="panda_link0">
    <collision>
      <origin xyz="0 0 0.03"/>
      <geometry><box size="0.08 0.08 0.06"/></geometry>
    </collision>
  </link>
  <link name="panda_link1">
    <collision>
      <origin xyz="0.25 0 0"/>
      <geometry><box size="0.44 0.05 0.05"/></geometry>
    </collision>
  </link>
  <link name="panda_link2">
    <collision>
      <origin xyz="0.2 0 0"/>
      <geometry><box size="0.36 0.05 0.05"/></geometry>
    </collision>
  </link>
  <link name="panda_hand">
    <collision>
      <origin xyz="0.03 0 0"/>
      <geometry><box size="0.04 0.04 0.04"/></geometry>
    </collision>
  </link>
  <link name="panda_leftfinger">
    <collision>
      <geometry><box size="0.02 0.01 0.01"/></geometry>
    </collision>
  </link>
  <link name="panda_rightfinger">
    <collision>
      <geometry><box size="0.02 0.01 0.01"/></geometry>
    </collision>
  </link>
  <joint name="panda_joint1" type="revolute">
    <parent link="panda_link0"/>
    <child link="panda_link1"/>
    <origin xyz="0 0 0.1"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9" upper="2.9" effort="87" velocity="2.175"/>
  </joint>
  <joint name="panda_joint2" type="revolute">
    <parent link="panda_link1"/>
    <child link="panda_link2"/>
    <origin xyz="0.5 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9" upper="2.9" effort="87" velocity="2.175"/>
  </joint>
  <joint name="panda_hand_joint" type="fixed">
    <parent link="panda_link2"/>
    <child link="panda_hand"/>
    <origin xyz="0.4 0 0"/>
  </joint>
  <joint name="panda_finger_joint1" type="fixed">
    <parent link="panda_hand"/>
    <child link="panda_leftfinger"/>
    <origin xyz="0.08 0.02 0"/>
    <axis xyz="0 1 0"/>
  </joint>
  <joint name="panda_finger_joint2" type="fixed">
    <parent link="panda_hand"/>
    <child link="panda_rightfinger"/>
    <origin xyz="0.08 -0.02 0"/>
    <axis xyz="0 -1 0"/>
    <mimic joint="panda_finger_joint1"/>
  </joint>
</robot>
