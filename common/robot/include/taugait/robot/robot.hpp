// The one seam that makes the simulator and the real robot interchangeable (the design's hardware seam): a robot
// is anything that takes joint targets and reports joint state, in the spirit of ros2_control's
// hardware interface. BulletRobot (sim/), ServoRobot (hardware/) and DdsRobot (services/) are
// robots; the substrate controller only ever talks to this interface.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <taugait/robot/joint_values.hpp>

namespace taugait::robot {

// One value per joint, in the robot's servo order; sized by the robot (its URDF's servo joints).
using JointArray = JointValues<double>;

// The Quadratot, the default robot: nine joints, [hip, knee] of legs 0..3, then the midline joint.
inline constexpr std::size_t kQuadratotJoints = 9;
inline constexpr const char* kQuadratotJointNames[kQuadratotJoints] = {
    "upper_left_hip",   "upper_left_knee", "lower_left_hip",   "lower_left_knee", "lower_right_hip",
    "lower_right_knee", "upper_right_hip", "upper_right_knee", "midline"};

// Per-servo error bits of RobotState::error_flags: the Dynamixel Protocol 1.0 status error byte
// (bits 0..6) plus taugait's own. Equal to the JOINT_ERROR_* / JOINT_FLAG_* constants of
// idl/joint.idl (checked at compile time where both are visible).
namespace flags {
inline constexpr std::uint16_t voltage = 1, angle_limit = 2, overheat = 4, range = 8, checksum = 16, overload = 32,
                               instruction = 64;
inline constexpr std::uint16_t command_clamped = 256, no_response = 512, torque_off = 1024;
// not_started: the servo's position was never read (or was lost), so it gets no goal and no torque;
// safety_hold: the robot ignores commands and holds a safe pose (another servo's alarm).
inline constexpr std::uint16_t not_started = 2048, safety_hold = 4096;
}  // namespace flags

inline std::vector<std::string> quadratot_joint_names() {
  return {std::begin(kQuadratotJointNames), std::end(kQuadratotJointNames)};
}

struct JointTargets {
  std::uint64_t seq = 0;
  JointArray position{};            // rad
  std::optional<JointArray> speed;  // rad/s moving-speed limits
};

struct BasePose {
  std::array<double, 3> position{};               // m, world
  std::array<double, 4> orientation{0, 0, 0, 1};  // x, y, z, w
  std::array<double, 3> linear_velocity{};
  std::array<double, 3> angular_velocity{};
};

struct RobotState {
  double time = 0;                // s since the robot (or trial) started
  std::uint64_t command_seq = 0;  // seq of the last targets applied
  JointArray position{}, velocity{}, load{}, temperature{};
  JointArray voltage{};                      // V at the servo (0 = not measured, as in simulation)
  JointValues<std::uint16_t> error_flags{};  // robot::flags
  std::optional<BasePose> base;              // known in simulation or with a tracker
  bool torso_contact = false;                // the body touches the ground (known in simulation)
};

// Targets of `joints` joints at the zero pose, no speed limits.
inline JointTargets zero_targets(std::size_t joints, std::uint64_t seq = 0) {
  JointTargets t;
  t.seq = seq;
  t.position = JointArray(joints);
  return t;
}

// A state of `joints` joints, every value 0.
inline RobotState sized_state(std::size_t joints) {
  RobotState s;
  s.position = s.velocity = s.load = s.temperature = s.voltage = JointArray(joints);
  s.error_flags = JointValues<std::uint16_t>(joints);
  return s;
}

class Robot {
 public:
  virtual ~Robot() = default;
  // Applies targets. A simulated robot then advances one control period (write -> step -> read).
  virtual void write(const JointTargets& targets) = 0;
  virtual RobotState read() = 0;
};

}  // namespace taugait::robot
