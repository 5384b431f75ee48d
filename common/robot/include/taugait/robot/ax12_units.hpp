// Dynamixel AX-12A units (docs/hardware.md 1): positions 0..1023 over 300 degrees, 512 = centre,
// 0.29326 degrees per unit; Moving Speed and Present Speed 0.111 rpm per unit; load in 1/1023 of
// the maximum torque. Shared by the simulator's servo model and the hardware bridge.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>

namespace taugait::robot::ax12 {

inline constexpr double kRadPerUnit = (300.0 / 1023.0) * std::numbers::pi / 180.0;  // 0.005118 rad
inline constexpr int kCentre = 512;
inline constexpr int kMaxUnit = 1023;
inline constexpr double kRadPerSecPerSpeedUnit = 0.111 * 2.0 * std::numbers::pi / 60.0;  // 0.011624

// A register value in double, clamped before it is rounded: rounding 1e308 to an integer is
// undefined (in practice LONG_MIN, the wrong end of the range).
inline int clamped_units(double units, int lo, int hi) {
  return static_cast<int>(std::lround(std::clamp(units, static_cast<double>(lo), static_cast<double>(hi))));
}

// Nearest unit for an angle from the centre (rad), clamped to 0..1023 (callers refuse NaN).
inline int position_units(double rad) {
  return clamped_units(kCentre + rad / kRadPerUnit, 0, kMaxUnit);
}
inline double position_rad(int units) {
  return (units - kCentre) * kRadPerUnit;
}
// The angle an angle reads back as after quantisation.
inline double quantise_position(double rad) {
  return position_rad(position_units(rad));
}

// Moving Speed register: 1..1023 (0 means "maximum, no control" on the AX-12).
inline int speed_units(double rad_per_s) {
  return clamped_units(std::fabs(rad_per_s) / kRadPerSecPerSpeedUnit, 1, kMaxUnit);
}
inline double speed_rad(int units) {
  return units * kRadPerSecPerSpeedUnit;
}

}  // namespace taugait::robot::ax12
