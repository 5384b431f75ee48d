<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <!-- The package is named "taugait", not "taugait_msgs": ROS 2 derives the DDS type name from
       the package name, and taugait's types are taugait::msg::dds_::X_ on the wire, so only the
       package "taugait" (types taugait/msg/X) matches them. -->
  <name>taugait</name>
  <version>0.1.0</version>
  <description>ROS 2 interface definitions of taugait's DDS topics (rt/taugait/*), field for field the IDL in taugait's idl/ directory, so that ros2 topic echo /taugait/joint_state and rosbag2 can read them.</description>
  <maintainer email="taugait@localhost">taugait</maintainer>
  <license>Apache-2.0</license>

  <buildtool_depend>ament_cmake</buildtool_depend>
  <buildtool_depend>rosidl_default_generators</buildtool_depend>
  <exec_depend>rosidl_default_runtime</exec_depend>
  <member_of_group>rosidl_interface_packages</member_of_group>

  <export>
    <build_type>ament_cmake</build_type>
  </export>
</package>
