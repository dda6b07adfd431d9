<?xml version="1.0"?>
<!-- A three-joint arm for lesplan's tests (authored for lesplan). Collision meshes are
     package:// URIs in four formats (see meshes/make_meshes.py for their exact vertices); the
     visual meshes do not exist, since lesplan never reads visual geometry. At q = 0 the arm
     stands upright along +z: base z in [0, 0.1], link1 [0.1, 0.4], link2 [0.4, 0.65], link3
     [0.65, 0.75], tool (fingers) [0.75, 0.81]. -->
<robot name="lesplan_test_arm">
  <link name="base_link">
    <visual>
      <geometry><mesh filename="package://lesplan_test_description/meshes/visual/base.dae"/></geometry>
    </visual>
    <collision>
      <geometry><mesh filename="package://lesplan_test_description/meshes/base.stl"/></geometry>
    </collision>
  </link>
  <link name="link1">
    <visual>
      <geometry><mesh filename="package://lesplan_test_description/meshes/visual/link1.dae"/></geometry>
    </visual>
    <collision>
      <geometry><mesh filename="package://lesplan_test_description/meshes/link1.stl"/></geometry>
    </collision>
  </link>
  <link name="link2">
    <visual>
      <geometry><mesh filename="package://lesplan_test_description/meshes/visual/link2.dae"/></geometry>
    </visual>
    <collision>
      <geometry>
        <mesh filename="package://lesplan_test_description/meshes/link2.obj" scale="0.5 0.5 0.5"/>
      </geometry>
    </collision>
  </link>
  <link name="link3">
    <visual>
      <geometry><mesh filename="package://lesplan_test_description/meshes/visual/link3.dae"/></geometry>
    </visual>
    <collision>
      <geometry><mesh filename="package://lesplan_test_description/meshes/link3.dae"/></geometry>
    </collision>
  </link>
  <link name="tool">
    <visual>
      <geometry><mesh filename="package://lesplan_test_description/meshes/visual/tool.stl"/></geometry>
    </visual>
    <collision>
      <geometry><mesh filename="package://lesplan_test_description/meshes/fingers.dae"/></geometry>
    </collision>
  </link>
  <joint name="joint1" type="revolute">
    <parent link="base_link"/><child link="link1"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9" upper="2.9" effort="10" velocity="1"/>
  </joint>
  <joint name="joint2" type="revolute">
    <parent link="link1"/><child link="link2"/>
    <origin xyz="0 0 0.3" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.5" upper="1.5" effort="10" velocity="1"/>
  </joint>
  <joint name="joint3" type="revolute">
    <parent link="link2"/><child link="link3"/>
    <origin xyz="0 0 0.25" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.0" upper="2.0" effort="10" velocity="1"/>
  </joint>
  <joint name="tool_joint" type="fixed">
    <parent link="link3"/><child link="tool"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/>
  </joint>
</robot>
