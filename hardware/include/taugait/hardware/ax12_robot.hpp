// The real robot behind the seam: nine AX-12A on an Ax12Bus (configs/hardware/quadratot.yaml).
// write() sync-writes the goals (NaN never gets here; out-of-range goals are clamped and
// flagged); read() reads position, speed, load, voltage and temperature of every servo (one READ
// each: AX servos have no sync read), reporting a servo that does not answer by its flag without
// stopping the others, and recovering a servo from an overload shutdown by rewriting its Torque
// Limit (at most once per second, so a servo that keeps overloading is not hammered).
#pragma once

#include <array>
#include <chrono>
#include <string>

#include <taugait/hardware/ax12_bus.hpp>
#include <taugait/robot/robot.hpp>

namespace taugait::hardware {

struct HardwareConfig {
  std::string port = "/dev/ttyUSB0";
  unsigned baud = 1000000;
  double read_timeout_ms = 3;
  double cycle_rate = 40;
  double command_timeout = 0.5, limp_after = 0;
  int torque_limit = 1023, compliance_margin = 1, compliance_slope = 32;
  struct Joint {
    std::uint8_t id = 0;
    double offset = 0;
    int direction = 1;
  };
  std::array<Joint, robot::kJointCount> joints{};
  double leg_limit = 1.0471975511965976, midline_limit = 0.4014257279586958;
  robot::JointArray crouch{};
  double crouch_time = 1.0;
};
HardwareConfig load_hardware_config(const std::string& path);

class Ax12Robot : public robot::Robot {
 public:
  Ax12Robot(Ax12Bus& bus, HardwareConfig config);
  // Start-up configuration of every servo: return delay 0, compliance, torque limit, angle limits
  // from the joint limits, torque on. Returns the ids that did not answer.
  std::vector<std::uint8_t> configure();
  void write(const robot::JointTargets& targets) override;
  robot::RobotState read() override;
  void torque_off();
  int units_of(std::size_t joint, double rad) const;
  double rad_of(std::size_t joint, int units) const;

 private:
  Ax12Bus& bus_;
  HardwareConfig c_;
  robot::RobotState last_;
  std::array<bool, robot::kJointCount> clamped_{};
  // Overload recovery (rewrite Torque Limit), at most once per second per servo.
  std::array<std::chrono::steady_clock::time_point, robot::kJointCount> last_recovery_{};

 public:
  std::size_t recoveries() const { return recoveries_; }

 private:
  std::size_t recoveries_ = 0;
  double limit(std::size_t j) const { return j == 8 ? c_.midline_limit : c_.leg_limit; }
};

}  // namespace taugait::hardware
