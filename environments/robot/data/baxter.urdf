<?xml version="1.0"?>
<!--
  Rethink Baxter, authored for lesplan from the published kinematic facts (Rethink Robotics'
  Baxter robot description: its DH parameters, link lengths and joint limits):
  - Each arm: fixed mount on the torso (left (0.024645, 0.219645, 0.118588) yaw +pi/4, right
    (0.024645, -0.219645, 0.118588) yaw -pi/4), then s0 at (0.055695, 0, 0.011038) in the mount;
    the s0 joint frame is DH frame 0. Joints follow the standard DH table
    A_i = RotZ(q_i + offset_i) TransZ(d_i) TransX(a_i) RotX(alpha_i): joint i+1's origin in link i
    is xyz = (a_i, 0, d_i) with rotation RotX(alpha_i) RotZ(offset_{i+1}) (only s1 has an offset,
    +pi/2: RotX(-pi/2) RotZ(pi/2) is written as rpy (-pi/2, pi/2, 0)). The hand is DH frame 7.
  - Limits: the published joint limits.
  - Collision volumes (primitives only): cylinders of radius 0.06 m along each long link with
    the published lengths (upper shoulder 0.2722, upper elbow 0.273, upper forearm 0.272, wrist
    0.165) and a 0.06 m cylinder around each pitch joint (s1, e1, w1) covering the offsets a_i;
    the hand is a 0.04 m cylinder. The torso (0.30 x 0.28 x 0.78 box), head (0.20 x 0.30 x 0.22)
    and pedestal (0.15 m column and foot) are fixed links: obstacles for both arms, checked by
    self-collision. Sizes are rounded up so that the primitives cover the real links.
  - No inertial or visual elements: kinematics and collision checking only.
-->
<robot name="baxter">
  <!-- base: the Baxter base frame (torso bottom plate); the world frame of the scenes -->
  <link name="base">

  </link>
  <!-- torso: fixed to the base; an obstacle for both arms -->
  <link name="torso">
    <collision> <!-- torso body x -0.20..0.10, y +-0.14, z -0.20..0.58: between the arm mounts (upper-shoulder columns start at |y| = 0.199) -->
      <origin xyz="-0.05 0 0.19" rpy="0 0 0"/>
      <geometry><box size="0.3 0.28 0.78"/></geometry>
    </collision>
  </link>
  <!-- head: fixed (head pan not planned) -->
  <link name="head">
    <collision> <!-- head and screen, z 0.61..0.83 -->
      <origin xyz="0.06 0 0.72" rpy="0 0 0"/>
      <geometry><box size="0.2 0.3 0.22"/></geometry>
    </collision>
  </link>
  <!-- pedestal: fixed below the base -->
  <link name="pedestal">
    <collision> <!-- pedestal column z -0.90..-0.20 -->
      <origin xyz="0 0 -0.55" rpy="0 0 0"/>
      <geometry><cylinder radius="0.15" length="0.7"/></geometry>
    </collision>
    <collision> <!-- pedestal foot -->
      <origin xyz="0 0 -0.9" rpy="0 0 0"/>
      <geometry><box size="0.8 0.8 0.06"/></geometry>
    </collision>
  </link>
  <joint name="torso_t0" type="fixed">
    <parent link="base"/>
    <child link="torso"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <joint name="head_pan" type="fixed">
    <parent link="torso"/>
    <child link="head"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <joint name="pedestal_fixed" type="fixed">
    <parent link="base"/>
    <child link="pedestal"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <!-- left arm mount on the torso -->
  <link name="left_arm_mount">

  </link>
  <joint name="left_torso_arm_mount" type="fixed">
    <parent link="torso"/>
    <child link="left_arm_mount"/>
    <origin xyz="0.024645 0.219645 0.118588" rpy="0 0 0.7853981633974483"/>
  </joint>
  <!-- left upper_shoulder: frame = DH frame 0 rotated by q1 (+ offset) -->
  <link name="left_upper_shoulder">
    <collision> <!-- upper-shoulder column along s0 (length 0.2722) -->
      <origin xyz="0 0 0.1361" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.2722"/></geometry>
    </collision>
    <collision> <!-- s1 housing around the s1 axis (link y) -->
      <origin xyz="0.069 0 0.27035" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.06" length="0.14"/></geometry>
    </collision>
  </link>
  <joint name="left_s0" type="revolute">
    <parent link="left_arm_mount"/>
    <child link="left_upper_shoulder"/>
    <origin xyz="0.055695 0 0.011038" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.7017" upper="1.7017" effort="50" velocity="2.0"/>
  </joint>
  <!-- left lower_shoulder: frame = DH frame 1 rotated by q2 (+ offset); volume covered by the neighbouring housings -->
  <link name="left_lower_shoulder">

  </link>
  <joint name="left_s1" type="revolute">
    <parent link="left_upper_shoulder"/>
    <child link="left_lower_shoulder"/>
    <origin xyz="0.069 0 0.27035" rpy="-1.5707963267948966 1.5707963267948966 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.147" upper="1.047" effort="50" velocity="2.0"/>
  </joint>
  <!-- left upper_elbow: frame = DH frame 2 rotated by q3 (+ offset) -->
  <link name="left_upper_elbow">
    <collision> <!-- upper elbow along e0 (length 0.273), z 0.05..0.323 -->
      <origin xyz="0 0 0.1865" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.273"/></geometry>
    </collision>
    <collision> <!-- e1 housing around the e1 axis -->
      <origin xyz="0.069 0 0.36435" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.06" length="0.14"/></geometry>
    </collision>
  </link>
  <joint name="left_e0" type="revolute">
    <parent link="left_lower_shoulder"/>
    <child link="left_upper_elbow"/>
    <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.0542" upper="3.0542" effort="50" velocity="2.0"/>
  </joint>
  <!-- left lower_elbow: frame = DH frame 3 rotated by q4 (+ offset); volume covered by the neighbouring housings -->
  <link name="left_lower_elbow">

  </link>
  <joint name="left_e1" type="revolute">
    <parent link="left_upper_elbow"/>
    <child link="left_lower_elbow"/>
    <origin xyz="0.069 0 0.36435" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.05" upper="2.618" effort="50" velocity="2.0"/>
  </joint>
  <!-- left upper_forearm: frame = DH frame 4 rotated by q5 (+ offset) -->
  <link name="left_upper_forearm">
    <collision> <!-- upper forearm along w0 (length 0.272), z 0.05..0.322 -->
      <origin xyz="0 0 0.186" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.272"/></geometry>
    </collision>
    <collision> <!-- w1 housing around the w1 axis -->
      <origin xyz="0.01 0 0.37429" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.06" length="0.12"/></geometry>
    </collision>
  </link>
  <joint name="left_w0" type="revolute">
    <parent link="left_lower_elbow"/>
    <child link="left_upper_forearm"/>
    <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.059" upper="3.059" effort="50" velocity="4.0"/>
  </joint>
  <!-- left lower_forearm: frame = DH frame 5 rotated by q6 (+ offset); volume covered by the neighbouring housings -->
  <link name="left_lower_forearm">

  </link>
  <joint name="left_w1" type="revolute">
    <parent link="left_upper_forearm"/>
    <child link="left_lower_forearm"/>
    <origin xyz="0.01 0 0.37429" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.5708" upper="2.094" effort="50" velocity="4.0"/>
  </joint>
  <!-- left wrist: frame = DH frame 6 rotated by q7 (+ offset) -->
  <link name="left_wrist">
    <collision> <!-- wrist along w2 (length 0.165) -->
      <origin xyz="0 0 0.0825" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.165"/></geometry>
    </collision>
  </link>
  <joint name="left_w2" type="revolute">
    <parent link="left_lower_forearm"/>
    <child link="left_wrist"/>
    <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.059" upper="3.059" effort="50" velocity="4.0"/>
  </joint>
  <!-- left hand: DH frame 7 (end of the arm chain) -->
  <link name="left_hand">
    <collision> <!-- hand (radius 0.04), z -0.065..0.035 -->
      <origin xyz="0 0 -0.015" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.1"/></geometry>
    </collision>
  </link>
  <joint name="left_hand_fixed" type="fixed">
    <parent link="left_wrist"/>
    <child link="left_hand"/>
    <origin xyz="0 0 0.229525" rpy="0 0 0"/>
  </joint>
  <!-- right arm mount on the torso -->
  <link name="right_arm_mount">

  </link>
  <joint name="right_torso_arm_mount" type="fixed">
    <parent link="torso"/>
    <child link="right_arm_mount"/>
    <origin xyz="0.024645 -0.219645 0.118588" rpy="0 0 -0.7853981633974483"/>
  </joint>
  <!-- right upper_shoulder: frame = DH frame 0 rotated by q1 (+ offset) -->
  <link name="right_upper_shoulder">
    <collision> <!-- upper-shoulder column along s0 (length 0.2722) -->
      <origin xyz="0 0 0.1361" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.2722"/></geometry>
    </collision>
    <collision> <!-- s1 housing around the s1 axis (link y) -->
      <origin xyz="0.069 0 0.27035" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.06" length="0.14"/></geometry>
    </collision>
  </link>
  <joint name="right_s0" type="revolute">
    <parent link="right_arm_mount"/>
    <child link="right_upper_shoulder"/>
    <origin xyz="0.055695 0 0.011038" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.7017" upper="1.7017" effort="50" velocity="2.0"/>
  </joint>
  <!-- right lower_shoulder: frame = DH frame 1 rotated by q2 (+ offset); volume covered by the neighbouring housings -->
  <link name="right_lower_shoulder">

  </link>
  <joint name="right_s1" type="revolute">
    <parent link="right_upper_shoulder"/>
    <child link="right_lower_shoulder"/>
    <origin xyz="0.069 0 0.27035" rpy="-1.5707963267948966 1.5707963267948966 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.147" upper="1.047" effort="50" velocity="2.0"/>
  </joint>
  <!-- right upper_elbow: frame = DH frame 2 rotated by q3 (+ offset) -->
  <link name="right_upper_elbow">
    <collision> <!-- upper elbow along e0 (length 0.273), z 0.05..0.323 -->
      <origin xyz="0 0 0.1865" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.273"/></geometry>
    </collision>
    <collision> <!-- e1 housing around the e1 axis -->
      <origin xyz="0.069 0 0.36435" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.06" length="0.14"/></geometry>
    </collision>
  </link>
  <joint name="right_e0" type="revolute">
    <parent link="right_lower_shoulder"/>
    <child link="right_upper_elbow"/>
    <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.0542" upper="3.0542" effort="50" velocity="2.0"/>
  </joint>
  <!-- right lower_elbow: frame = DH frame 3 rotated by q4 (+ offset); volume covered by the neighbouring housings -->
  <link name="right_lower_elbow">

  </link>
  <joint name="right_e1" type="revolute">
    <parent link="right_upper_elbow"/>
    <child link="right_lower_elbow"/>
    <origin xyz="0.069 0 0.36435" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.05" upper="2.618" effort="50" velocity="2.0"/>
  </joint>
  <!-- right upper_forearm: frame = DH frame 4 rotated by q5 (+ offset) -->
  <link name="right_upper_forearm">
    <collision> <!-- upper forearm along w0 (length 0.272), z 0.05..0.322 -->
      <origin xyz="0 0 0.186" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.272"/></geometry>
    </collision>
    <collision> <!-- w1 housing around the w1 axis -->
      <origin xyz="0.01 0 0.37429" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.06" length="0.12"/></geometry>
    </collision>
  </link>
  <joint name="right_w0" type="revolute">
    <parent link="right_lower_elbow"/>
    <child link="right_upper_forearm"/>
    <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.059" upper="3.059" effort="50" velocity="4.0"/>
  </joint>
  <!-- right lower_forearm: frame = DH frame 5 rotated by q6 (+ offset); volume covered by the neighbouring housings -->
  <link name="right_lower_forearm">

  </link>
  <joint name="right_w1" type="revolute">
    <parent link="right_upper_forearm"/>
    <child link="right_lower_forearm"/>
    <origin xyz="0.01 0 0.37429" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.5708" upper="2.094" effort="50" velocity="4.0"/>
  </joint>
  <!-- right wrist: frame = DH frame 6 rotated by q7 (+ offset) -->
  <link name="right_wrist">
    <collision> <!-- wrist along w2 (length 0.165) -->
      <origin xyz="0 0 0.0825" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.165"/></geometry>
    </collision>
  </link>
  <joint name="right_w2" type="revolute">
    <parent link="right_lower_forearm"/>
    <child link="right_wrist"/>
    <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.059" upper="3.059" effort="50" velocity="4.0"/>
  </joint>
  <!-- right hand: DH frame 7 (end of the arm chain) -->
  <link name="right_hand">
    <collision> <!-- hand (radius 0.04), z -0.065..0.035 -->
      <origin xyz="0 0 -0.015" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.1"/></geometry>
    </collision>
  </link>
  <joint name="right_hand_fixed" type="fixed">
    <parent link="right_wrist"/>
    <child link="right_hand"/>
    <origin xyz="0 0 0.229525" rpy="0 0 0"/>
  </joint>
</robot>
