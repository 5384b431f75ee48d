// The real Quadratot's bus settings (configs/hardware/quadratot.yaml): the port, each joint's
// servo id, model, offset and direction, the limits, the start-up and alarm policies. load refuses what
// it does not understand, naming the key; save writes a file load reads back to the same config
// (`taugait bus calibrate` writes its offsets that way, into a copy).
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <taugait/robot/robot.hpp>
#include <taugait/robot/servo_model.hpp>

namespace taugait::hardware {

// What the bridge does about a servo whose position it could not read at start-up: start without
// it (no goal, no torque; it is brought up once it answers) or refuse to start.
enum class MissingServo { wait, refuse };

struct HardwareConfig {
  struct Joint {
    std::uint8_t id = 0;
    double offset = 0;
    int direction = 1;
    const robot::ServoModel* model = robot::kServoModels[0];  // AX-12A; every joint of a bus speaks one protocol
    std::string name;                                         // "" = joint_name's default
    double limit = 0;  // rad, |angle| allowed; 0 = leg_limit (or midline_limit: limit())
    bool operator==(const Joint&) const = default;
  };
  // `n` joints, servo id = joint index.
  static std::vector<Joint> numbered_joints(std::size_t n = robot::kQuadratotJoints) {
    std::vector<Joint> j(n);
    for (std::size_t i = 0; i < j.size(); ++i) j[i].id = static_cast<std::uint8_t>(i);
    return j;
  }
  std::string port = "/dev/ttyUSB0";
  unsigned baud = 1000000;
  // The USB adapter's latency (ms) to plan with; nullopt = find out (sysfs latency_timer).
  std::optional<double> adapter_latency_ms;
  double read_margin_ms = 2;  // added to every reply timeout for the host's scheduling
  double cycle_rate = 40;
  double command_timeout = 0.5, limp_after = 0;
  int torque_limit = 1023, compliance_margin = 1, compliance_slope = 32;
  std::vector<Joint> joints = numbered_joints();  // in the robot's joint order, 1..robot::kMaxJoints
  double leg_limit = 1.0471975511965976, midline_limit = 0.4014257279586958;
  robot::JointArray crouch = robot::JointArray(robot::kQuadratotJoints);
  double crouch_time = 1.0;
  // Start-up: how long to keep asking for positions, and the speed cap of the first moves.
  double startup_timeout = 1.0;
  MissingServo missing_servo = MissingServo::wait;
  double ramp_time = 2.0, ramp_speed = 1.0;  // s, rad/s
  double rejoin_after = 0.25;                // s of silence after which a servo is started again
  // Alarms: beyond these a servo goes limp and the others crouch.
  double max_temperature = 65, min_voltage = 9.0, max_voltage = 12.6;  // deg C, V
  int overload_alarm_count = 3;                                        // overloads within the window
  double overload_alarm_window = 10;                                   // s

  std::size_t joint_count() const { return joints.size(); }
  // The joint's own `limit` when it has one; else midline_limit for the Quadratot's midline joint
  // (joint 8 of nine) and leg_limit for every other joint.
  double limit(std::size_t joint) const {
    if (joints[joint].limit > 0) return joints[joint].limit;
    return joints.size() == robot::kQuadratotJoints && joint == 8 ? midline_limit : leg_limit;
  }
  // The joint's name: its `name`, else the Quadratot's for a nine-joint bus, else "joint N".
  std::string joint_name(std::size_t joint) const {
    if (!joints[joint].name.empty()) return joints[joint].name;
    if (joints.size() == robot::kQuadratotJoints) return robot::kQuadratotJointNames[joint];
    return "joint " + std::to_string(joint);
  }
  std::vector<std::string> joint_names() const {
    std::vector<std::string> names;
    for (std::size_t j = 0; j < joints.size(); ++j) names.push_back(joint_name(j));
    return names;
  }
  robot::DxlProtocol protocol() const { return joints[0].model->protocol; }
  bool operator==(const HardwareConfig&) const = default;
};

HardwareConfig load_hardware_config(const std::string& path);
// configs/hardware/quadratot.yaml of the source tree this was built from.
std::string default_hardware_config_path();
// Writes `c` as YAML with comments; `header` goes first as a comment (where the file came from).
void save_hardware_config(const HardwareConfig& c, const std::string& path, const std::string& header = "");

}  // namespace taugait::hardware
