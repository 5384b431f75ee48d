// The Dynamixel models taugait knows, as data (docs/hardware.md, "Servo models"): which protocol
// a model speaks, where its control table keeps what the bridge reads and writes, its units, and
// the torque-speed line at 12 V that the simulator's servo model uses. One table for the
// simulator, the bridge, the emulator and the bus tools, so a model is described once.
//
// A register of size 0 does not exist on that model (the AX-12A has no Operating Mode and no
// Hardware Error Status: its status packet's error byte carries the alarms).
#pragma once

#include <array>
#include <cstdint>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

namespace taugait::robot {

enum class DxlProtocol : std::uint8_t { v1 = 1, v2 = 2 };

struct Register {
  std::uint16_t address = 0;
  std::uint8_t size = 0;  // bytes; 0 = the model has no such register
  constexpr bool exists() const { return size != 0; }
};

// What the "load" register means on a model: a share of the maximum torque (AX-12A: 1/1023,
// bit 10 = direction; XL430: 0.1 % signed) or a motor current (XM430: 2.69 mA signed).
enum class LoadKind : std::uint8_t { ax_share, share_signed, current_signed };

struct ServoModel {
  std::string_view name;  // as the e-manual spells it, e.g. "XL430-W250"
  std::uint16_t model_number = 0;
  DxlProtocol protocol = DxlProtocol::v1;

  // Control table.
  Register id, baud_rate, return_delay, operating_mode, min_position_limit, max_position_limit, temperature_limit,
      min_voltage_limit, max_voltage_limit, shutdown, torque_enable, hardware_error_status, goal_position,
      profile_velocity, present_load, present_velocity, present_position, present_voltage, present_temperature;

  // Units. Positions: counts per radian and the count at 0 rad; velocity registers in rad/s per
  // count; load per LoadKind; voltage 0.1 V per count.
  double counts_per_rad = 0;
  int centre_count = 0, max_count = 0;
  double rad_per_s_per_count = 0;
  LoadKind load_kind = LoadKind::ax_share;
  double load_unit = 0;  // share of max torque (ax_share, share_signed) or A (current_signed) per count

  // The torque-speed line at 12 V (the simulator's servo model), the current at stall, and the
  // supply it accepts.
  double stall_torque_nm = 0, no_load_speed_rad_s = 0, stall_current_a = 0;
  double min_supply_v = 0, max_supply_v = 0;

  int position_count(double rad) const;  // nearest count, clamped to 0..max_count
  double position_rad(int count) const { return (count - centre_count) / counts_per_rad; }
};

namespace detail {
inline constexpr double kRpm = 2 * std::numbers::pi / 60;

// AX-12A (Protocol 1.0): 1024 counts over 300 degrees, 0.111 rpm per speed count.
inline constexpr ServoModel kAx12a{
    .name = "AX-12A",
    .model_number = 12,
    .protocol = DxlProtocol::v1,
    .id = {3, 1},
    .baud_rate = {4, 1},
    .return_delay = {5, 1},
    .operating_mode = {},
    .min_position_limit = {6, 2},
    .max_position_limit = {8, 2},
    .temperature_limit = {11, 1},
    .min_voltage_limit = {12, 1},
    .max_voltage_limit = {13, 1},
    .shutdown = {18, 1},
    .torque_enable = {24, 1},
    .hardware_error_status = {},
    .goal_position = {30, 2},
    .profile_velocity = {32, 2},  // Moving Speed
    .present_load = {40, 2},
    .present_velocity = {38, 2},
    .present_position = {36, 2},
    .present_voltage = {42, 1},
    .present_temperature = {43, 1},
    .counts_per_rad = 1023.0 / (300.0 * std::numbers::pi / 180.0),
    .centre_count = 512,
    .max_count = 1023,
    .rad_per_s_per_count = 0.111 * kRpm,
    .load_kind = LoadKind::ax_share,
    .load_unit = 1.0 / 1023,
    .stall_torque_nm = 1.5,
    .no_load_speed_rad_s = 6.18,
    .stall_current_a = 1.5,
    .min_supply_v = 9.0,
    .max_supply_v = 12.0,
};

// The X series' 430 family (Protocol 2.0): 4096 counts per turn, 2048 = centre, 0.229 rpm per
// velocity count; the same addresses for everything the bridge uses.
inline constexpr ServoModel x430(std::string_view name, std::uint16_t number, LoadKind load, double load_unit,
                                 double stall, double no_load_rpm, double stall_amps, double min_v, double max_v) {
  return ServoModel{
      .name = name,
      .model_number = number,
      .protocol = DxlProtocol::v2,
      .id = {7, 1},
      .baud_rate = {8, 1},
      .return_delay = {9, 1},
      .operating_mode = {11, 1},
      .min_position_limit = {52, 4},
      .max_position_limit = {48, 4},
      .temperature_limit = {31, 1},
      .min_voltage_limit = {34, 2},
      .max_voltage_limit = {32, 2},
      .shutdown = {63, 1},
      .torque_enable = {64, 1},
      .hardware_error_status = {70, 1},
      .goal_position = {116, 4},
      .profile_velocity = {112, 4},
      .present_load = {126, 2},
      .present_velocity = {128, 4},
      .present_position = {132, 4},
      .present_voltage = {144, 2},
      .present_temperature = {146, 1},
      .counts_per_rad = 4096.0 / (2 * std::numbers::pi),
      .centre_count = 2048,
      .max_count = 4095,
      .rad_per_s_per_count = 0.229 * kRpm,
      .load_kind = load,
      .load_unit = load_unit,
      .stall_torque_nm = stall,
      .no_load_speed_rad_s = no_load_rpm * kRpm,
      .stall_current_a = stall_amps,
      .min_supply_v = min_v,
      .max_supply_v = max_v,
  };
}
inline constexpr ServoModel kXl430 = x430("XL430-W250", 1060, LoadKind::share_signed, 0.001, 1.5, 61, 1.4, 6.5, 12.0);
inline constexpr ServoModel kXm430 =
    x430("XM430-W350", 1020, LoadKind::current_signed, 0.00269, 4.1, 46, 2.3, 10.0, 14.8);
}  // namespace detail

inline constexpr std::array<const ServoModel*, 3> kServoModels{&detail::kAx12a, &detail::kXl430, &detail::kXm430};

inline std::string servo_model_names() {
  std::string names;
  for (const ServoModel* m : kServoModels) names += (names.empty() ? "" : ", ") + std::string(m->name);
  return names;
}

// Accepts the e-manual's name in any case, and the short forms ax12a, xl430, xm430.
inline const ServoModel* find_servo_model(std::string_view name) {
  auto folded = [](std::string_view s) {
    std::string f;
    for (char c : s)
      if (c != '-' && c != '_') f += static_cast<char>(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c);
    return f;
  };
  const std::string wanted = folded(name);
  for (const ServoModel* m : kServoModels) {
    const std::string full = folded(m->name);
    if (wanted == full || (wanted.size() >= 5 && full.rfind(wanted, 0) == 0 && wanted.find('w') == std::string::npos))
      return m;
  }
  return nullptr;
}

inline const ServoModel* servo_model_of_number(std::uint16_t model_number) {
  for (const ServoModel* m : kServoModels)
    if (m->model_number == model_number) return m;
  return nullptr;
}

// find_servo_model, or std::invalid_argument naming the models there are.
inline const ServoModel& servo_model(std::string_view name) {
  if (const ServoModel* m = find_servo_model(name)) return *m;
  throw std::invalid_argument("unknown servo model '" + std::string(name) + "' (known: " + servo_model_names() + ")");
}

inline int ServoModel::position_count(double rad) const {
  const double c = centre_count + rad * counts_per_rad;
  if (!(c > 0)) return 0;  // NaN too: callers refuse it, but a cast of NaN is undefined
  // c > 0, so adding 0.5 and truncating rounds half up; std::lround would differ only at 0.5 minus
  // an ulp, but every committed trial was computed this way and must replay bit for bit.
  return c >= max_count ? max_count : static_cast<int>(c + 0.5);  // NOLINT(bugprone-incorrect-roundings)
}

}  // namespace taugait::robot
