#include <taugait/hardware/ax12_robot.hpp>

#include <algorithm>
#include <cmath>

#include <taugait/config/field_reader.hpp>
#include <taugait/hardware/serial_port.hpp>
#include <taugait/hardware/virtual_bus.hpp>
#include <taugait/robot/ax12_units.hpp>

namespace taugait::hardware {

namespace a = ax12_address;
namespace units = robot::ax12;

HardwareConfig load_hardware_config(const std::string& path) {
  config::FieldReader r(config::load_file(path), path);
  HardwareConfig c;
  c.port = r.text("port", c.port);
  c.baud = static_cast<unsigned>(r.integer("baud", static_cast<int>(c.baud), 9600, 1000000));
  if (std::find(supported_bauds().begin(), supported_bauds().end(), c.baud) == supported_bauds().end())
    r.fail("baud",
           std::to_string(c.baud) + " is not a rate the serial port can be set to (" + supported_bauds_text() + ")");
  c.read_timeout_ms = r.number("read_timeout_ms", c.read_timeout_ms, 0.1, 1000);
  c.cycle_rate = r.number("cycle_rate", c.cycle_rate, 1, 500);
  c.command_timeout = r.number("command_timeout", c.command_timeout, 0.01, 60);
  c.limp_after = r.number("limp_after", c.limp_after, 0, 3600);
  c.torque_limit = r.integer("torque_limit", c.torque_limit, 0, 1023);
  c.compliance_margin = r.integer("compliance_margin", c.compliance_margin, 0, 255);
  c.compliance_slope = r.integer("compliance_slope", c.compliance_slope, 1, 254);
  c.leg_limit = r.number("leg_limit", c.leg_limit, 0, 2.6);
  c.midline_limit = r.number("midline_limit", c.midline_limit, 0, 2.6);
  c.crouch_time = r.number("crouch_time", c.crouch_time, 0, 10);
  const YAML::Node joints = r.node("joints");
  if (!joints || !joints.IsSequence() || joints.size() != robot::kJointCount)
    r.fail("joints", "expected 9 joints in taugait's joint order");
  for (std::size_t j = 0; j < robot::kJointCount; ++j) {
    config::FieldReader jr(joints[j], path + ": joints[" + std::to_string(j) + "]");
    c.joints[j].id = static_cast<std::uint8_t>(jr.integer("id", j, 0, 253));
    c.joints[j].offset = jr.number("offset", 0, -3.2, 3.2);
    c.joints[j].direction = jr.integer("direction", 1, -1, 1);
    if (c.joints[j].direction == 0) jr.fail("direction", "must be 1 or -1");
    for (std::size_t k = 0; k < j; ++k) {
      if (c.joints[k].id == c.joints[j].id) {
        jr.fail("id", "servo id " + std::to_string(c.joints[j].id) + " is joint " + std::to_string(k) + "'s too");
      }
    }
    jr.finish();
  }
  if (const YAML::Node crouch = r.node("crouch")) {
    if (!crouch.IsSequence() || crouch.size() != robot::kJointCount) r.fail("crouch", "expected 9 angles");
    for (std::size_t j = 0; j < robot::kJointCount; ++j) {
      // The pose every servo is sent to on shutdown: a NaN here would become goal 0 (-150 deg).
      const double limit = j == 8 ? c.midline_limit : c.leg_limit;
      double v = NAN;
      try {
        v = crouch[j].as<double>();
      } catch (const YAML::Exception&) {
        r.fail("crouch", "angle " + std::to_string(j) + " is not a number");
      }
      if (!std::isfinite(v) || std::fabs(v) > limit) {
        r.fail("crouch", "angle " + std::to_string(j) + " is " + crouch[j].Scalar() + ", not within +-" +
                             std::to_string(limit) + " rad");
      }
      c.crouch[j] = v;
    }
  }
  r.finish();
  return c;
}

Ax12Robot::Ax12Robot(Ax12Bus& bus, HardwareConfig config) : bus_(bus), c_(std::move(config)) {}

int Ax12Robot::units_of(std::size_t j, double rad) const {
  return units::position_units(c_.joints[j].direction * (rad - c_.joints[j].offset));
}
double Ax12Robot::rad_of(std::size_t j, int u) const {
  return c_.joints[j].direction * units::position_rad(u) + c_.joints[j].offset;
}

std::vector<std::uint8_t> Ax12Robot::configure() {
  std::vector<std::uint8_t> silent;
  for (std::size_t j = 0; j < robot::kJointCount; ++j) {
    const auto id = c_.joints[j].id;
    const int lo = std::min(units_of(j, -limit(j)), units_of(j, limit(j)));
    const int hi = std::max(units_of(j, -limit(j)), units_of(j, limit(j)));
    const std::uint8_t delay[] = {0};
    const std::uint8_t compliance[] = {
        static_cast<std::uint8_t>(c_.compliance_margin), static_cast<std::uint8_t>(c_.compliance_margin),
        static_cast<std::uint8_t>(c_.compliance_slope), static_cast<std::uint8_t>(c_.compliance_slope)};
    const std::uint8_t on[] = {1};
    const bool ok =
        bus_.write(id, a::return_delay, delay) && bus_.write_word(id, a::cw_limit, static_cast<unsigned>(lo)) &&
        bus_.write_word(id, a::ccw_limit, static_cast<unsigned>(hi)) && bus_.write(id, a::cw_margin, compliance) &&
        bus_.write_word(id, a::torque_limit, static_cast<unsigned>(c_.torque_limit)) &&
        bus_.write(id, a::torque_enable, on);
    if (!ok) silent.push_back(id);
  }
  return silent;
}

void Ax12Robot::write(const robot::JointTargets& t) {
  std::vector<protocol1::SyncEntry> entries;
  for (std::size_t j = 0; j < robot::kJointCount; ++j) {
    const double goal = std::clamp(t.position[j], -limit(j), limit(j));
    clamped_[j] = goal != t.position[j];
    const unsigned u = static_cast<unsigned>(units_of(j, goal));
    const unsigned speed = t.speed ? static_cast<unsigned>(units::speed_units((*t.speed)[j])) : 0;
    entries.push_back({c_.joints[j].id,
                       {static_cast<std::uint8_t>(u & 0xFF), static_cast<std::uint8_t>(u >> 8),
                        static_cast<std::uint8_t>(speed & 0xFF), static_cast<std::uint8_t>(speed >> 8)}});
  }
  bus_.sync_write(a::goal_position, 4, entries);  // goal + moving speed, one broadcast packet
  last_.command_seq = t.seq;
}

robot::RobotState Ax12Robot::read() {
  for (std::size_t j = 0; j < robot::kJointCount; ++j) {
    protocol1::ErrorFlags e;
    const auto data = bus_.read(c_.joints[j].id, a::present_position, 8, &e);  // position .. temperature
    std::uint16_t flags = clamped_[j] ? robot::flags::command_clamped : 0;
    if (!data) {
      last_.error_flags[j] = flags | robot::flags::no_response;  // keep the last readings
      continue;
    }
    const auto& d = *data;
    const int pos = d[0] | (d[1] << 8), speed = d[2] | (d[3] << 8), load = d[4] | (d[5] << 8);
    last_.position[j] = rad_of(j, pos);
    const double sign = (speed & 1024) ? -1.0 : 1.0;
    last_.velocity[j] = c_.joints[j].direction * sign * units::speed_rad(speed & 1023);
    last_.load[j] = c_.joints[j].direction * ((load & 1024) ? -1.0 : 1.0) * 1.5 * (load & 1023) / 1023.0;
    last_.temperature[j] = d[7];
    flags |= e.bits;
    if (e.overload() && std::chrono::steady_clock::now() - last_recovery_[j] > std::chrono::seconds(1)) {
      last_recovery_[j] = std::chrono::steady_clock::now();
      if (bus_.write_word(c_.joints[j].id, a::torque_limit, static_cast<unsigned>(c_.torque_limit))) ++recoveries_;
    }
    last_.error_flags[j] = flags;
  }
  return last_;
}

void Ax12Robot::torque_off() {
  std::vector<protocol1::SyncEntry> entries;
  for (const auto& j : c_.joints) entries.push_back({j.id, {0}});
  bus_.sync_write(a::torque_enable, 1, entries);
}

}  // namespace taugait::hardware
