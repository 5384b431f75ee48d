// The Dynamixel AX-12A as the simulator drives it (configs/robot/ax12a.yaml, docs/hardware.md 1).
//
// Goal: quantised to servo units (0.2933 deg, 512 = centre), clamped to the joint limits.
// Drive fraction u from the compliance law on the error e (units): 0 within the margin, then
// punch/1023 rising linearly to 1 over the slope. The motor is a DC motor with the linear
// torque-speed line T = stall * (u - w / no_load_speed), so at full drive it reaches
// no_load_speed unloaded and stall torque at rest; Torque Limit scales it.
// So at rest the torque is proportional to the error (the servo's real compliance) and the back
// EMF damps motion. Moving Speed caps the drive at speed / no_load_speed. The simulator applies
// the torque explicitly each physics step; with the back-EMF damping b = stall/no_load_speed =
// 0.24 N m s/rad and the lightest link (the lower leg, ~6e-4 kg m^2 about the knee) b*dt/I
// stays below 1 at 480 Hz, so the explicit step is stable.
#pragma once

#include <cstdint>
#include <optional>

#include <taugait/sim/sim_config.hpp>

namespace taugait::sim {

struct ServoReading {
  double position = 0;     // rad, quantised to units
  double velocity = 0;     // rad/s, quantised to 0.111 rpm
  double load = 0;         // N m estimate, quantised to stall/1023
  double temperature = 0;  // deg C
  std::uint16_t error_flags = 0;
};

class Ax12Model {
 public:
  Ax12Model(const ServoParams& params, double lower, double upper);

  // Sets the goal (rad from centre) and optional moving speed (rad/s). Returns true when the goal
  // had to be clamped to the joint limits (reported as JOINT_FLAG_COMMAND_CLAMPED).
  bool set_goal(double rad, std::optional<double> speed = std::nullopt);
  double goal() const { return goal_; }
  // Motor torque (N m) at this joint position and velocity.
  double torque(double position, double velocity) const;
  // Advances the thermal and overload state by dt with the torque the motor applied.
  void update(double applied_torque, double dt);
  ServoReading read(double position, double velocity, double applied_torque) const;
  bool torque_off() const { return torque_limit_ == 0; }
  void recover(int torque_limit = 1023);  // rewrites Torque Limit after an overload

 private:
  ServoParams p_;
  double lower_, upper_;
  double goal_ = 0;
  std::optional<double> speed_;
  bool clamped_ = false;
  int torque_limit_;
  double temperature_;
  double overload_for_ = 0;  // s above the overload torque
  bool overload_ = false;
};

}  // namespace taugait::sim
