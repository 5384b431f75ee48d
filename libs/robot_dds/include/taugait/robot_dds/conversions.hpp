// The robot seam's types to and from the DDS messages, and the check every command gets before
// it reaches a robot: a command with a NaN or infinite value is refused as a whole (and
// counted); out-of-range values are left for the robot to clamp and flag.
#pragma once

#include <optional>
#include <string>

#include <taugait/msg/joint.h>
#include <taugait/msg/odometry.h>
#include <taugait/robot/robot.hpp>

namespace taugait::robot_dds {

// The targets in `cmd`, or the reason they are unusable ("position[3] is NaN").
struct CheckedCommand {
  std::optional<robot::JointTargets> targets;
  std::string problem;
};
CheckedCommand check_command(const msg::JointCommand& cmd);

msg::JointCommand to_command(const robot::JointTargets& targets, const std::string& source);
msg::JointState to_joint_state(const robot::RobotState& state, std::uint64_t seq, std::uint32_t rejected_commands,
                               const std::string& source);
msg::Odometry to_odometry(const robot::RobotState& state, std::uint64_t seq, const std::string& source);
robot::RobotState from_joint_state(const msg::JointState& s);

// Wall-clock stamp (CLOCK_REALTIME) for the messages' stamp fields.
void stamp_now(std::int32_t& sec, std::uint32_t& nanosec);

}  // namespace taugait::robot_dds
