#include <taugait/hardware/x_servo_bus.hpp>

#include <algorithm>
#include <cmath>

#include <taugait/hardware/control_table.hpp>

namespace taugait::hardware {

namespace p2 = protocol2;

namespace {
// The 430 family's addresses (the same on every model taugait knows).
constexpr std::uint16_t kReturnDelay = 9, kOperatingMode = 11, kMaxLimit = 48, kTorqueEnable = 64, kHardwareError = 70,
                        kProfileAcceleration = 108, kProfileVelocity = 112, kPresentLoad = 126,
                        kPresentTemperature = 146;
constexpr std::uint8_t kPositionControl = 3;
// Start-up's one READ: Return Delay Time .. Present Temperature.
constexpr std::uint16_t kProbeFrom = kReturnDelay, kProbeLength = kPresentTemperature - kReturnDelay + 1;
// Each cycle's Sync Read: Present Load .. Present Temperature (21 bytes).
constexpr std::uint16_t kSampleLength = kPresentTemperature - kPresentLoad + 1;

std::int64_t at(std::span<const std::uint8_t> d, std::uint16_t from, std::uint16_t address, std::uint8_t size) {
  return p2::little_endian_value(d.subspan(address - from, size));
}
// Profile Velocity for a speed cap (in the velocity unit of the 430 family, which they share): 0
// means no profile (as fast as it goes), so a cap is >= 1.
std::int64_t profile_velocity(double rad_per_s, const robot::ServoModel& m) {
  if (rad_per_s <= 0) return 0;
  return std::clamp<std::int64_t>(std::llround(rad_per_s / m.rad_per_s_per_count), 1, 32767);
}
}  // namespace

XServoBus::XServoBus(Protocol2Bus& bus, const HardwareConfig& c) : ServoBusOver(bus) {
  for (const auto& joint : c.joints) {
    models_.push_back(joint.model);
    ids_.push_back(joint.id);
  }
}

const robot::ServoModel& XServoBus::model_of(std::uint8_t id) const {
  for (std::size_t j = 0; j < ids_.size(); ++j)
    if (ids_[j] == id) return *models_[j];
  return *models_[0];
}

int XServoBus::count_of(std::size_t joint, double servo_rad) const {
  return models_[joint]->position_count(servo_rad);
}
double XServoBus::rad_of(std::size_t joint, int count) const {
  return models_[joint]->position_rad(count);
}

std::optional<ServoProbe> XServoBus::probe(std::uint8_t id) {
  const auto d = bus_.read(id, kProbeFrom, kProbeLength);
  if (!d) return std::nullopt;
  const robot::ServoModel& m = model_of(id);
  ServoProbe p;
  p.return_delay = static_cast<int>(at(*d, kProbeFrom, kReturnDelay, 1));
  p.operating_mode = static_cast<int>(at(*d, kProbeFrom, kOperatingMode, 1));
  p.max_limit = static_cast<int>(at(*d, kProbeFrom, m.max_position_limit.address, 4));
  p.min_limit = static_cast<int>(at(*d, kProbeFrom, m.min_position_limit.address, 4));
  p.position = static_cast<int>(at(*d, kProbeFrom, m.present_position.address, 4));
  p.voltage = static_cast<double>(at(*d, kProbeFrom, m.present_voltage.address, 2)) / 10.0;
  p.temperature = static_cast<int>(at(*d, kProbeFrom, m.present_temperature.address, 1));
  return p;
}

std::optional<std::size_t> XServoBus::settle_eeprom(std::uint8_t id, const ServoProbe& was, int lo, int hi) {
  const bool delay = was.return_delay != 0, mode = was.operating_mode != kPositionControl,
             limits = was.min_limit != lo || was.max_limit != hi;
  if (!delay && !mode && !limits) return 0;
  // The EEPROM takes writes only with torque off (an Access Error otherwise).
  auto ok = [](const std::optional<p2::StatusError>& e) { return e && e->code() == 0; };
  if (!ok(bus_.write_value(id, kTorqueEnable, 1, 0))) return std::nullopt;
  std::size_t bytes = 0;
  if (delay) {
    if (!ok(bus_.write_value(id, kReturnDelay, 1, 0))) return std::nullopt;
    bytes += 1;
  }
  if (mode) {
    if (!ok(bus_.write_value(id, kOperatingMode, 1, kPositionControl))) return std::nullopt;
    bytes += 1;
  }
  if (limits) {  // Max Position Limit (48) then Min Position Limit (52)
    p2::Bytes both = p2::little_endian_bytes(hi, 4);
    const p2::Bytes min = p2::little_endian_bytes(lo, 4);
    both.insert(both.end(), min.begin(), min.end());
    if (!ok(bus_.write(id, kMaxLimit, both))) return std::nullopt;
    bytes += 8;
  }
  return bytes;
}

bool XServoBus::hold_and_enable(std::uint8_t id, int goal, double speed, const HardwareConfig&) {
  // RAM, one WRITE of 108..119: no acceleration profile, the speed cap, the goal. Then torque on.
  p2::Bytes ram = p2::little_endian_bytes(0, 4);
  for (const std::int64_t v : {profile_velocity(speed, model_of(id)), std::int64_t{goal}}) {
    const p2::Bytes b = p2::little_endian_bytes(v, 4);
    ram.insert(ram.end(), b.begin(), b.end());
  }
  const auto written = bus_.write(id, kProfileAcceleration, ram);
  if (!written || written->code() != 0) return false;
  const auto on = bus_.write_value(id, kTorqueEnable, 1, 1);
  return on && on->code() == 0;
}

void XServoBus::write_goals(std::span<const ServoGoal> goals) {
  std::vector<p2::SyncWriteEntry> entries;
  for (const auto& g : goals) {
    p2::Bytes data = p2::little_endian_bytes(profile_velocity(g.speed, model_of(g.id)), 4);
    const p2::Bytes goal = p2::little_endian_bytes(g.position, 4);
    data.insert(data.end(), goal.begin(), goal.end());
    entries.push_back({g.id, std::move(data)});
  }
  if (!entries.empty()) bus_.sync_write(kProfileVelocity, 8, entries);  // Profile Velocity + Goal Position
}

std::vector<std::optional<ServoSample>> XServoBus::read(std::span<const std::uint8_t> ids) {
  std::vector<std::optional<ServoSample>> out;
  for (const auto& r : bus_.sync_read(kPresentLoad, kSampleLength, ids)) {
    if (!r.data) {
      out.emplace_back();
      continue;
    }
    const robot::ServoModel& m = model_of(r.id);
    const auto& d = *r.data;
    ServoSample s;
    s.position = static_cast<int>(at(d, kPresentLoad, m.present_position.address, 4));
    s.velocity = static_cast<double>(at(d, kPresentLoad, m.present_velocity.address, 4)) * m.rad_per_s_per_count;
    const double load = static_cast<double>(at(d, kPresentLoad, m.present_load.address, 2)) * m.load_unit;
    s.load = m.load_kind == robot::LoadKind::current_signed ? load * m.stall_torque_nm / m.stall_current_a
                                                            : load * m.stall_torque_nm;
    s.voltage = static_cast<double>(at(d, kPresentLoad, m.present_voltage.address, 2)) / 10.0;
    s.temperature = static_cast<int>(at(d, kPresentLoad, m.present_temperature.address, 1));
    if (r.error.alert()) {  // which hardware error: one more READ, only then
      const auto e = bus_.read(r.id, kHardwareError, 1);
      const std::uint8_t bits = e ? (*e)[0] : std::uint8_t{0};
      if (bits & x_error::input_voltage) s.error |= robot::flags::voltage;
      if (bits & x_error::overheating) s.error |= robot::flags::overheat;
      // An encoder fault or an electrical shock also holds the torque off until a Reboot: an overload to us.
      if (bits & (x_error::overload | x_error::electrical_shock | x_error::encoder)) s.error |= robot::flags::overload;
    }
    out.push_back(s);
  }
  return out;
}

void XServoBus::torque_off(std::uint8_t id) {
  bus_.write_value(id, kTorqueEnable, 1, 0);
}

void XServoBus::torque_off_all(std::span<const std::uint8_t> ids) {
  std::vector<p2::SyncWriteEntry> entries;
  for (auto id : ids) entries.push_back({id, {0}});
  bus_.sync_write(kTorqueEnable, 1, entries);
}

Recovery XServoBus::recover_overload(std::uint8_t id, const HardwareConfig&) {
  // An X-series servo holds its torque off after an overload until it is rebooted; then it must
  // be started again like a new one (its position read, goal = where it is, torque on).
  const auto e = bus_.reboot(id);
  return e && e->code() == 0 ? Recovery::restart : Recovery::failed;
}

std::chrono::microseconds XServoBus::expected_read(std::size_t servos) const {
  return bus_.timing().expected(14 + servos, servos, 11 + kSampleLength);
}

std::chrono::microseconds XServoBus::expected_goal_write(std::size_t servos) const {
  return bus_.timing().wire(14 + servos * 9);
}

}  // namespace taugait::hardware
