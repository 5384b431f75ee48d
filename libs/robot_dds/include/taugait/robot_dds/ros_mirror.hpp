// ROS 2 standard mirrors of the robot's state, so stock ROS 2 tools see the robot without any
// taugait package: rt/joint_states (sensor_msgs/msg/JointState, the URDF's joint names),
// rt/tf (tf2_msgs/msg/TFMessage: odom -> the URDF's root link, when the base pose is known) and
// rt/robot_description (std_msgs/msg/String: the URDF, reliable and transient local, so a late
// robot_state_publisher, RViz2 or foxglove_bridge gets it). Types and QoS are ROS 2's own
// (docs/interoperability.md). The taugait topics stay the primary ones: the mirrors carry less
// (no flags, temperatures or voltages) and have no exclusive ownership.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <taugait/msg/ros_mirror.h>
#include <taugait/robot/robot.hpp>

namespace taugait::dds {
class Participant;
}

namespace taugait::robot_dds {

// name = the URDF joint names in servo order; position, velocity, effort (= load) per joint.
sensor_msgs::msg::JointStateMessage to_ros_joint_state(const robot::RobotState& state,
                                                       const std::vector<std::string>& joint_names, std::int32_t sec,
                                                       std::uint32_t nanosec);

// One transform odom_frame -> base_frame from the base pose; nullopt when the state has none
// (a real robot without a tracker).
std::optional<tf2_msgs::msg::TFMessage> to_ros_tf(const robot::RobotState& state, const std::string& odom_frame,
                                                  const std::string& base_frame, std::int32_t sec,
                                                  std::uint32_t nanosec);

// The root link of a URDF (parsed by urdfdom). Throws std::invalid_argument naming `origin`
// when the text is not a URDF.
std::string urdf_root_link(const std::string& urdf_xml, const std::string& origin);

struct RosMirrorOptions {
  std::filesystem::path urdf;            // published on rt/robot_description; its root link is tf's child
  std::string odom_frame = "odom";       // tf's parent frame
  std::vector<std::string> joint_names;  // joint_states' names, in servo order
};

class RosMirror {
 public:
  // Reads the URDF (std::invalid_argument naming the file when unreadable or not a URDF) and
  // publishes it once on the latched rt/robot_description.
  RosMirror(dds::Participant& participant, const RosMirrorOptions& options);
  ~RosMirror();
  RosMirror(const RosMirror&) = delete;
  RosMirror& operator=(const RosMirror&) = delete;

  // joint_states, and tf when the state has a base pose, stamped as the taugait sample they
  // mirror (so a ROS tool and a taugait tool can pair them).
  void publish(const robot::RobotState& state, std::int32_t sec, std::uint32_t nanosec);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace taugait::robot_dds
