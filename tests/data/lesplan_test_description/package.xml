<?xml version="1.0"?>
<!-- A small ROS-style robot description package, authored for lesplan's tests. -->
<package format="3">
  <name>lesplan_test_description</name>
  <version>0.1.0</version>
  <description>A three-joint test arm whose collision meshes are binary STL, ASCII STL, OBJ and
    COLLADA files addressed by package:// URIs (lesplan test fixture).</description>
  <maintainer email="lesplan@example.org">lesplan</maintainer>
  <license>MIT</license>
  <buildtool_depend>ament_cmake</buildtool_depend>
  <export>
    <build_type>ament_cmake</build_type>
  </export>
</package>
