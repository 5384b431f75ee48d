#include <taugait/sim/servo_model.hpp>

#include <algorithm>
#include <cmath>

#include <taugait/robot/ax12_units.hpp>
#include <taugait/robot/robot.hpp>

namespace taugait::sim {

namespace ax12 = robot::ax12;

Ax12Model::Ax12Model(const ServoParams& params, double lower, double upper)
    : p_(params),
      lower_(lower),
      upper_(upper),
      torque_limit_(params.torque_limit),
      temperature_(params.ambient_temperature) {}

bool Ax12Model::set_goal(double rad, std::optional<double> speed) {
  // Quantise first (the register holds units), then keep the goal within the joint's units.
  // The outermost units still inside the joint limits (rounding could land just outside).
  const int lo = static_cast<int>(std::ceil(ax12::kCentre + lower_ / ax12::kRadPerUnit - 1e-9));
  const int hi = static_cast<int>(std::floor(ax12::kCentre + upper_ / ax12::kRadPerUnit + 1e-9));
  // In double first: a finite but huge goal (1e308) must land on its own side's limit.
  const double want = std::round(ax12::kCentre + rad / ax12::kRadPerUnit);
  const int units = ax12::clamped_units(want, std::max(lo, 0), std::min(hi, ax12::kMaxUnit));
  clamped_ = units != want;
  goal_ = ax12::position_rad(units);
  speed_ = speed ? std::optional<double>(ax12::speed_rad(ax12::speed_units(*speed))) : std::nullopt;
  return clamped_;
}

double Ax12Model::torque(double position, double velocity) const {
  const double limit = p_.stall_torque * torque_limit_ / 1023.0;
  if (limit <= 0) return 0;
  const double e_units = (goal_ - position) / ax12::kRadPerUnit;
  const double mag = std::fabs(e_units);
  double u = 0;
  if (mag > p_.compliance_margin) {
    u = std::min(1.0, p_.punch / 1023.0 + (mag - p_.compliance_margin) / p_.compliance_slope);
    if (e_units < 0) u = -u;
  }
  if (speed_) {
    const double cap = std::min(1.0, *speed_ / p_.no_load_speed);
    u = std::clamp(u, -cap, cap);
  }
  // The DC motor's torque-speed line at drive u, limited by Torque Limit.
  return std::clamp(limit * (u - velocity / p_.no_load_speed), -limit, limit);
}

void Ax12Model::update(double applied_torque, double dt) {
  const double load = std::fabs(applied_torque);
  const double heat = p_.heating * (load / p_.stall_torque) * (load / p_.stall_torque);
  temperature_ += dt * (heat - (temperature_ - p_.ambient_temperature) / p_.cooling_time);
  if (p_.overload_shutdown && torque_limit_ > 0) {
    overload_for_ = load > p_.overload_torque ? overload_for_ + dt : 0;
    if (overload_for_ >= p_.overload_time) {
      torque_limit_ = 0;  // the alarm zeroes Torque Limit: limp, but still answering
      overload_ = true;
    }
  }
}

void Ax12Model::recover(int torque_limit) {
  torque_limit_ = torque_limit;
  overload_ = false;
  overload_for_ = 0;
}

ServoReading Ax12Model::read(double position, double velocity, double applied_torque) const {
  ServoReading r;
  r.position = ax12::quantise_position(position);
  const double speed_unit = ax12::kRadPerSecPerSpeedUnit;
  r.velocity = std::round(velocity / speed_unit) * speed_unit;
  const double load_unit = p_.stall_torque / 1023.0;
  r.load = std::round(applied_torque / load_unit) * load_unit;
  r.temperature = std::round(temperature_);
  if (clamped_) r.error_flags |= robot::flags::command_clamped;
  if (overload_) r.error_flags |= robot::flags::overload;
  if (torque_limit_ == 0) r.error_flags |= robot::flags::torque_off;
  return r;
}

}  // namespace taugait::sim
