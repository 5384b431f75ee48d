// The robot seam's types to and from the DDS messages, and the checks every message gets before
// it reaches a robot or a controller: a command with a NaN or infinite value, or a message whose
// per-joint sequences do not hold exactly the robot's joint count, is refused as a whole (and
// counted); out-of-range values are left for the robot to clamp and flag.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

#include <taugait/msg/joint.h>
#include <taugait/msg/odometry.h>
#include <taugait/robot/robot.hpp>

namespace taugait::robot_dds {

// The targets in `cmd` for a robot of `joints` joints, or the reason they are unusable
// ("position[3] is NaN", "position has 18 values; the robot has 9 joints"). speed may be empty
// when has_speed is false.
struct CheckedCommand {
  std::optional<robot::JointTargets> targets;
  std::string problem;
};
CheckedCommand check_command(const msg::JointCommand& cmd, std::size_t joints);

// The state in `s`, or why it cannot be read ("velocity has 18 values; the robot has 9 joints").
struct CheckedState {
  std::optional<robot::RobotState> state;
  std::string problem;
};
CheckedState check_joint_state(const msg::JointState& s, std::size_t joints);

msg::JointCommand to_command(const robot::JointTargets& targets, const std::string& source);
msg::JointState to_joint_state(const robot::RobotState& state, std::uint64_t seq, std::uint32_t rejected_commands,
                               const std::string& source);
msg::Odometry to_odometry(const robot::RobotState& state, std::uint64_t seq, const std::string& source);

// "position has 18 values; the robot has 9 joints", or "" when `size` equals `joints`.
std::string joint_count_problem(std::string_view field, std::size_t size, std::size_t joints);

// Wall-clock stamp (CLOCK_REALTIME) for the messages' stamp fields.
void stamp_now(std::int32_t& sec, std::uint32_t& nanosec);

}  // namespace taugait::robot_dds
