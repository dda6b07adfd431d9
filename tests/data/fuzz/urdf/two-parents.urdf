<?xml version="1.0"?>
<!--
  Franka Emika Panda, authored for lesplan from the published kinematic facts (Franka Emika's
  robot description: the Panda's DH parameters and joint limits):
  - Joints 1..7 follow the modified (Craig) DH table: joint i has origin
    xyz = (a, -d sin(alpha), d cos(alpha)), rpy = (alpha, 0, 0) and rotates about its local z,
    so that T(i-1, i) = RotX(alpha) TransX(a) RotZ(q_i) TransZ(d). The flange (link8) is 0.107 m
    along z7; the hand is yawed by -pi/4 about the flange z axis; the fingers are fixed, open
    (0.04 m each side of the hand centre, 0.0584 m above the hand base).
  - Limits: the published joint limits; velocity limits 2.175 rad/s (joints 1-4), 2.61 (5-7).
  - Collision volumes: primitives only. Each arm link is covered by capsules, written as a
    cylinder plus one sphere at each end (URDF has no capsule primitive), following the
    kinematic skeleton: from each joint origin to the next one, plus the joint-motor housing
    around each joint axis. Radii: 0.065 m for the joint 1/2/4 housings and 0.06 m for the
    shoulder, upper arm and forearm (the Panda's links are about 0.12-0.13 m across), 0.05 m for
    the wrist (links 6 and 7, about 0.1 m across), 0.03 m for the forearm ridge. The hand is a
    0.21 x 0.065 x 0.062 box (its body is about 0.2 m wide and 0.06 m deep), each finger a
    0.022 x 0.022 x 0.054 box. Sizes were rounded up so that the volumes cover the real links
    (fast planners use capsules of similar radii, or about 60 spheres of radius 0.012-0.08 m).
  - No inertial or visual elements: this model serves kinematics and collision checking only.
-->
<robot name="panda">
  <!-- link0 (base): frame = robot base frame -->
  <link name="panda_link0">
    <collision> <!-- capsule: base column, z 0 .. 0.25 (the cast base is about 0.18 m across) -->
      <origin xyz="0 0 0.11" rpy="0 0 0"/>
      <geometry><cylinder radius="0.09" length="0.1"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 0.06" rpy="0 0 0"/>
      <geometry><sphere radius="0.09"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 0.16" rpy="0 0 0"/>
      <geometry><sphere radius="0.09"/></geometry>
    </collision>
    <collision> <!-- rear connector housing -->
      <origin xyz="-0.11 0 0.06" rpy="0 0 0"/>
      <geometry><box size="0.1 0.16 0.12"/></geometry>
    </collision>
  </link>
  <!-- link1: joint-1 column; frame at (0, 0, 0.333), z = joint-1 axis -->
  <link name="panda_link1">
    <collision> <!-- capsule: shoulder column between base top and joint 2 -->
      <origin xyz="0 0 -0.09" rpy="0 0 0"/>
      <geometry><cylinder radius="0.065" length="0.12"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 -0.15" rpy="0 0 0"/>
      <geometry><sphere radius="0.065"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 -0.03" rpy="0 0 0"/>
      <geometry><sphere radius="0.065"/></geometry>
    </collision>
  </link>
  <!-- link2: shoulder; joint 3 is at (0, -0.316, 0) -->
  <link name="panda_link2">
    <collision> <!-- capsule: joint-2 motor housing along its axis -->
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.065" length="0.12"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 -0.06" rpy="0 0 0"/>
      <geometry><sphere radius="0.065"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 0.06" rpy="0 0 0"/>
      <geometry><sphere radius="0.065"/></geometry>
    </collision>
    <collision> <!-- capsule: upper arm, first part, along -y2 towards joint 3 -->
      <origin xyz="0 -0.095 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.06" length="0.19"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.06"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 -0.19 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.06"/></geometry>
    </collision>
  </link>
  <!-- link3: upper arm; frame at the elbow height, joint 4 at (0.0825, 0, 0) -->
  <link name="panda_link3">
    <collision> <!-- capsule: upper arm, second part, up to the elbow -->
      <origin xyz="0 0 -0.08" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.12"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 -0.14" rpy="0 0 0"/>
      <geometry><sphere radius="0.06"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 -0.02" rpy="0 0 0"/>
      <geometry><sphere radius="0.06"/></geometry>
    </collision>
  </link>
  <!-- link4: elbow; joint 5 at (-0.0825, 0.384, 0) -->
  <link name="panda_link4">
    <collision> <!-- capsule: joint-4 (elbow) housing along its axis -->
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.065" length="0.13"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 -0.065" rpy="0 0 0"/>
      <geometry><sphere radius="0.065"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 0.065" rpy="0 0 0"/>
      <geometry><sphere radius="0.065"/></geometry>
    </collision>
    <collision> <!-- capsule: forearm root: from the elbow axis towards joint 5 -->
      <origin xyz="-0.04125 0.05 0" rpy="-0.8809962820612887 -1.5707963267948966 0"/>
      <geometry><cylinder radius="0.06" length="0.129639"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.06"/></geometry>
    </collision>
    <collision>
      <origin xyz="-0.0825 0.1 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.06"/></geometry>
    </collision>
  </link>
  <!-- link5: forearm; frame at the wrist (joint 5) -->
  <link name="panda_link5">
    <collision> <!-- capsule: forearm along z5 (elbow side at z5 = -0.384) -->
      <origin xyz="0 0 -0.155" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.23"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 -0.27" rpy="0 0 0"/>
      <geometry><sphere radius="0.06"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 -0.04" rpy="0 0 0"/>
      <geometry><sphere radius="0.06"/></geometry>
    </collision>
    <collision> <!-- capsule: forearm lower ridge -->
      <origin xyz="0 0.075 -0.155" rpy="0 0 0"/>
      <geometry><cylinder radius="0.03" length="0.13"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0.075 -0.22" rpy="0 0 0"/>
      <geometry><sphere radius="0.03"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0.075 -0.09" rpy="0 0 0"/>
      <geometry><sphere radius="0.03"/></geometry>
    </collision>
  </link>
  <!-- link6: wrist; joint 7 at (0.088, 0, 0) -->
  <link name="panda_link6">
    <collision> <!-- capsule: joint-6 housing along its axis -->
      <origin xyz="0 0 -0.010000000000000002" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.08"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 -0.05" rpy="0 0 0"/>
      <geometry><sphere radius="0.06"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 0.03" rpy="0 0 0"/>
      <geometry><sphere radius="0.06"/></geometry>
    </collision>
    <collision> <!-- capsule: wrist offset towards joint 7 -->
      <origin xyz="0.044 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.05" length="0.088"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.05"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.088 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.05"/></geometry>
    </collision>
  </link>
  <!-- link7: last joint; flange frame link8 at (0, 0, 0.107) -->
  <link name="panda_link7">
    <collision> <!-- capsule: joint-7 housing and flange (flange at z7 = 0.107) -->
      <origin xyz="0 0 0.017499999999999998" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.115"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 -0.04" rpy="0 0 0"/>
      <geometry><sphere radius="0.05"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 0.075" rpy="0 0 0"/>
      <geometry><sphere radius="0.05"/></geometry>
    </collision>
  </link>
  <!-- link8: flange frame (no volume) -->
  <link name="panda_link8">

  </link>
  <!-- hand: yaw -pi/4 about the flange z axis -->
  <link name="panda_hand">
    <collision> <!-- gripper body 0.21 wide (y), 0.065 deep, 0.058 + margin tall -->
      <origin xyz="0 0 0.03" rpy="0 0 0"/>
      <geometry><box size="0.065 0.21 0.062"/></geometry>
    </collision>
  </link>
  <!-- left finger, fixed open (0.04 m from the hand centre) -->
  <link name="panda_leftfinger">
    <collision> <!-- finger 0.02 x 0.02 x 0.054 with 1 mm margin -->
      <origin xyz="0 0.01 0.027" rpy="0 0 0"/>
      <geometry><box size="0.022 0.022 0.054"/></geometry>
    </collision>
  </link>
  <!-- right finger, fixed open (0.04 m from the hand centre) -->
  <link name="panda_rightfinger">
    <collision> <!-- finger -->
      <origin xyz="0 -0.01 0.027" rpy="0 0 0"/>
      <geometry><box size="0.022 0.022 0.054"/></geometry>
    </collision>
  </link>
  <joint name="panda_joint1" type="revolute">
    <parent link="panda_link0"/>
    <child link="panda_link1"/>
    <origin xyz="0 0 0.333" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" effort="87" velocity="2.175"/>
  </joint>
  <joint name="panda_joint2" type="revolute">
    <parent link="panda_link1"/>
    <child link="panda_link2"/>
    <origin xyz="0 0 0" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.7628" upper="1.7628" effort="87" velocity="2.175"/>
  </joint>
  <joint name="panda_joint3" type="revolute">
    <parent link="panda_link2"/>
    <child link="panda_link3"/>
    <origin xyz="0 -0.316 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" effort="87" velocity="2.175"/>
  </joint>
  <joint name="panda_joint4" type="revolute">
    <parent link="panda_link3"/>
    <child link="panda_link4"/>
    <origin xyz="0.0825 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.0718" upper="-0.0698" effort="87" velocity="2.175"/>
  </joint>
  <joint name="panda_joint5" type="revolute">
    <parent link="panda_link4"/>
    <child link="panda_link5"/>
    <origin xyz="-0.0825 0.384 0" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" effort="87" velocity="2.61"/>
  </joint>
  <joint name="panda_joint6" type="revolute">
    <parent link="panda_link5"/>
    <child link="panda_link6"/>
    <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.0175" upper="3.7525" effort="87" velocity="2.61"/>
  </joint>
  <joint name="panda_joint7" type="revolute">
    <parent link="panda_link6"/>
    <child link="panda_link7"/>
    <origin xyz="0.088 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" effort="87" velocity="2.61"/>
  </joint>
  <joint name="panda_joint8" type="fixed">
    <parent link="panda_link7"/>
    <child link="panda_link8"/>
    <origin xyz="0 0 0.107" rpy="0 0 0"/>
  </joint>
  <joint name="panda_hand_joint" type="fixed">
    <parent link="panda_link8"/>
    <child link="panda_hand"/>
    <origin xyz="0 0 0" rpy="0 0 -0.7853981633974483"/>
  </joint>
  <joint name="panda_finger_joint1" type="fixed">
    <parent link="panda_hand"/>
    <child link="panda_leftfinger"/>
    <origin xyz="0 0.04 0.0584" rpy="0 0 0"/>
  </joint>
  <joint name="panda_finger_joint2" type="fixed">
    <parent link="panda_hand"/>
    <child link="panda_rightfinger"/>
    <origin xyz="0 -0.04 0.0584" rpy="0 0 0"/>
  </joint>
  <joint name="panda_extra_parent" type="fixed">
    <parent link="panda_link7"/>
    <child link="panda_link1"/>
  </joint>
</robot>
