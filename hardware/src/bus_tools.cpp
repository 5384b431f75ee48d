#include <taugait/hardware/bus_tools.hpp>

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <thread>

#include <taugait/hardware/control_table.hpp>
#include <taugait/robot/ax12_units.hpp>

namespace taugait::hardware {

namespace a = ax12_address;
using namespace std::chrono_literals;

namespace {
const robot::ServoModel& kX = robot::servo_model("XL430-W250");  // the 430 family's shared addresses

// Tools are not in a 25 ms cycle: a generous reply timeout that also covers an untuned USB
// adapter (16 ms) and a servo's factory return delay (0.5 ms).
constexpr auto kToolTimeout = 25ms;
int word_at(const protocol1::Bytes& d, std::size_t i) {
  return d[i] | (d[i + 1] << 8);
}
// After an EEPROM change a servo may take a moment longer than the write's nominal time (and a
// loaded host longer still to hear it): three pings 20 ms apart before calling it gone.
template <class Bus>
bool answers_soon(Bus& bus, std::uint8_t id) {
  for (int attempt = 0; attempt < 3; ++attempt) {
    if (bus.ping(id)) return true;
    std::this_thread::sleep_for(20ms);
  }
  return false;
}
std::string model_name(int number) {
  const robot::ServoModel* m = robot::servo_model_of_number(static_cast<std::uint16_t>(number));
  return m ? std::string(m->name) : fmt::format("model {}", number);
}
std::chrono::microseconds tool_timeout(unsigned baud) {
  // A ping's reply is 6 to 14 bytes; at 9600 bps that alone is up to 15 ms on the wire.
  return kToolTimeout + std::chrono::microseconds(static_cast<long>(2e7 / baud));
}
}  // namespace

std::uint8_t baud_register(unsigned bps, robot::DxlProtocol protocol) {
  if (std::find(supported_bauds().begin(), supported_bauds().end(), bps) == supported_bauds().end())
    throw BusToolError(
        fmt::format("{} bps is not a rate the serial port can be set to ({})", bps, supported_bauds_text()));
  if (protocol == robot::DxlProtocol::v2) {
    const auto it = std::find(kXBaudRates.begin(), kXBaudRates.end(), bps);
    if (it == kXBaudRates.end())
      throw BusToolError(
          fmt::format("an X-series servo cannot run at {} bps (it has 9600, 57600, 115200, 1000000, "
                      "2000000, 3000000, 4000000 and 4500000)",
                      bps));
    return static_cast<std::uint8_t>(it - kXBaudRates.begin());
  }
  if (bps > 1000000) throw BusToolError(fmt::format("an AX-12A cannot run at {} bps: 1 Mbps is its fastest", bps));
  const long v = std::lround(2e6 / bps) - 1;
  const double actual = v >= 0 && v <= 254 ? 2e6 / static_cast<double>(v + 1) : 0;
  if (v < 0 || v > 254 || std::fabs(actual - bps) > 0.03 * bps)
    throw BusToolError(
        fmt::format("an AX-12A cannot run at {} bps: the nearest it has is {:.0f} bps (register {}), "
                    "more than 3 % off",
                    bps, actual, v));
  return static_cast<std::uint8_t>(v);
}

std::vector<ServoInfo> scan_bus(const std::string& port, std::span<const unsigned> bauds,
                                std::span<const std::uint8_t> ids,
                                const std::function<void(unsigned, std::uint8_t)>& progress,
                                std::span<const robot::DxlProtocol> protocols) {
  static constexpr robot::DxlProtocol kBoth[] = {robot::DxlProtocol::v1, robot::DxlProtocol::v2};
  if (protocols.empty()) protocols = kBoth;
  std::vector<ServoInfo> found;
  for (unsigned baud : bauds) {
    SerialPort p(port, baud);
    for (const robot::DxlProtocol protocol : protocols) {
      if (protocol == robot::DxlProtocol::v1) {
        if (baud > 1000000) continue;  // no AX-12A at that rate
        Ax12Bus bus(p, tool_timeout(baud));
        for (std::uint8_t id : ids) {
          if (progress) progress(baud, id);
          if (!bus.ping(id)) continue;
          ServoInfo s;
          s.id = id;
          s.baud = baud;
          s.protocol = protocol;
          if (auto d = bus.read(id, a::model_number, 3)) {
            s.model = word_at(*d, 0);
            s.firmware = (*d)[2];
          }
          if (auto d = bus.read(id, a::present_voltage, 2)) {
            s.voltage = (*d)[0] / 10.0;
            s.temperature = (*d)[1];
          }
          s.model_name = model_name(s.model);
          found.push_back(s);
        }
      } else {
        Protocol2Bus bus(p, tool_timeout(baud));
        for (std::uint8_t id : ids) {
          if (id > protocol2::kMaxServoId) continue;
          if (progress) progress(baud, id);
          const auto ping = bus.ping(id);
          if (!ping) continue;
          ServoInfo s;
          s.id = id;
          s.baud = baud;
          s.protocol = protocol;
          s.model = ping->model_number;
          s.firmware = ping->firmware;
          if (auto d = bus.read(id, kX.present_voltage.address, 3)) {
            s.voltage = word_at(*d, 0) / 10.0;
            s.temperature = (*d)[2];
          }
          s.model_name = model_name(s.model);
          found.push_back(s);
        }
      }
    }
  }
  return found;
}

namespace {
// Renumbering in either protocol: refuse what would garble the bus, change the ID register with
// `write_id` (the servo answers as its new id, or not at all), then check both ids.
template <class Bus, class WriteId>
void renumber(Bus& bus, std::uint8_t from, std::uint8_t to, unsigned max_id, const WriteId& write_id) {
  if (to > max_id) throw BusToolError(fmt::format("id {} is not a servo id (0..{})", int(to), max_id));
  if (from == to) throw BusToolError(fmt::format("servo {} already has id {}", int(from), int(to)));
  if (!bus.ping(from)) throw BusToolError(fmt::format("no servo answers as id {}", int(from)));
  if (bus.ping(to))
    throw BusToolError(
        fmt::format("a servo already answers as id {}: two servos with one id garble every reply; "
                    "renumber or unplug it first",
                    int(to)));
  write_id();
  std::this_thread::sleep_for(20ms);  // EEPROM write
  if (!answers_soon(bus, to))
    throw BusToolError(fmt::format("servo {} does not answer as id {} after the change", int(from), int(to)));
  if (bus.ping(from)) throw BusToolError(fmt::format("a servo still answers as id {}", int(from)));
}
}  // namespace

void set_servo_id(Ax12Bus& bus, std::uint8_t from, std::uint8_t to) {
  renumber(bus, from, to, protocol1::kMaxServoId, [&] {
    const std::uint8_t v[] = {to};
    bus.transact(protocol1::write(from, a::id, v), to);
  });
}

void set_servo_id(Protocol2Bus& bus, std::uint8_t from, std::uint8_t to) {
  renumber(bus, from, to, protocol2::kMaxServoId, [&] {
    // ID is in the EEPROM area, which an X-series servo writes only with torque off.
    bus.write_value(from, kX.torque_enable.address, 1, 0);
    const std::uint8_t v[] = {to};
    bus.transact(protocol2::write(from, kX.id.address, v), to);
  });
}

void set_servo_baud(const std::string& port, unsigned baud, std::uint8_t id, unsigned new_baud,
                    robot::DxlProtocol protocol) {
  const std::uint8_t reg = baud_register(new_baud, protocol);
  if (protocol == robot::DxlProtocol::v2) {
    {
      SerialPort p(port, baud);
      Protocol2Bus bus(p, tool_timeout(baud));
      if (!bus.ping(id)) throw BusToolError(fmt::format("no servo answers as id {} at {} bps", int(id), baud));
      bus.write_value(id, kX.torque_enable.address, 1, 0);  // Baud Rate is EEPROM: torque off first
      const std::uint8_t v[] = {reg};
      bus.write(id, kX.baud_rate.address, v);
    }
    std::this_thread::sleep_for(20ms);
    SerialPort p(port, new_baud);
    Protocol2Bus bus(p, tool_timeout(new_baud));
    if (!answers_soon(bus, id))
      throw BusToolError(fmt::format("servo {} does not answer at {} bps after the change", int(id), new_baud));
    return;
  }
  {
    SerialPort p(port, baud);
    Ax12Bus bus(p, kToolTimeout);
    if (!bus.ping(id)) throw BusToolError(fmt::format("no servo answers as id {} at {} bps", int(id), baud));
    const std::uint8_t v[] = {reg};
    bus.write(id, a::baud_rate, v);  // the reply may already come at the new rate
  }
  std::this_thread::sleep_for(20ms);
  SerialPort p(port, new_baud);
  Ax12Bus bus(p, kToolTimeout + std::chrono::microseconds(static_cast<long>(2e7 / new_baud)));
  if (!answers_soon(bus, id))
    throw BusToolError(fmt::format("servo {} does not answer at {} bps after the change", int(id), new_baud));
}

std::optional<ServoReading> read_servo(Ax12Bus& bus, std::uint8_t id) {
  protocol1::ErrorFlags e;
  const auto d = bus.read(id, a::torque_enable, a::present_temperature - a::torque_enable + 1, &e);
  if (!d) return std::nullopt;
  auto at = [&](std::uint8_t address) { return word_at(*d, address - a::torque_enable); };
  ServoReading r;
  r.torque = (*d)[0] != 0;
  r.goal = at(a::goal_position);
  r.position = at(a::present_position);
  r.speed = at(a::present_speed);
  r.load = at(a::present_load);
  r.voltage = (*d)[a::present_voltage - a::torque_enable] / 10.0;
  r.temperature = (*d)[a::present_temperature - a::torque_enable];
  r.error = e.bits;
  return r;
}

std::string error_names(std::uint16_t bits) {
  static const char* names[] = {"voltage", "angle limit", "overheat", "range", "checksum", "overload", "instruction"};
  std::string out;
  for (int b = 0; b < 7; ++b)
    if (bits & (1u << b)) out += (out.empty() ? "" : ", ") + std::string(names[b]);
  return out.empty() ? "-" : out;
}

std::optional<XServoReading> read_servo(Protocol2Bus& bus, std::uint8_t id) {
  const std::uint16_t first = kX.torque_enable.address;
  const auto length = static_cast<std::uint16_t>(kX.present_temperature.address - first + 1);
  protocol2::StatusError e;
  const auto d = bus.read(id, first, length, &e);
  if (!d) return std::nullopt;
  auto at = [&](const robot::Register& r) {
    return protocol2::little_endian_value(std::span<const std::uint8_t>(*d).subspan(r.address - first, r.size));
  };
  XServoReading r;
  r.torque = (*d)[0] != 0;
  r.goal = at(kX.goal_position);
  r.position = at(kX.present_position);
  r.velocity = at(kX.present_velocity);
  r.load = at(kX.present_load);
  r.voltage = static_cast<double>(at(kX.present_voltage)) / 10.0;
  r.temperature = static_cast<int>(at(kX.present_temperature));
  r.hardware_error = static_cast<std::uint8_t>(at(kX.hardware_error_status));
  r.error = e;
  if (auto m = bus.read(id, kX.operating_mode.address, 1)) r.operating_mode = (*m)[0];
  return r;
}

std::string hardware_error_names(std::uint8_t bits) {
  static const std::pair<std::uint8_t, const char*> names[] = {{0x01, "input voltage"},
                                                               {0x04, "overheating"},
                                                               {0x08, "motor encoder"},
                                                               {0x10, "electrical shock"},
                                                               {0x20, "overload"}};
  std::string out;
  for (const auto& [bit, name] : names)
    if (bits & bit) out += (out.empty() ? "" : ", ") + std::string(name);
  return out.empty() ? "-" : out;
}

HardwareConfig calibrate_offsets(Protocol2Bus& bus, const HardwareConfig& c) {
  HardwareConfig out = c;
  std::string silent;
  for (std::size_t j = 0; j < c.joint_count(); ++j) {
    const robot::ServoModel& m = *c.joints[j].model;
    const auto d = bus.read(c.joints[j].id, m.present_position.address, m.present_position.size);
    if (!d) {
      silent += fmt::format("{}{} (servo {})", silent.empty() ? "" : ", ", c.joint_name(j), int(c.joints[j].id));
      continue;
    }
    const double offset = -c.joints[j].direction * m.position_rad(static_cast<int>(protocol2::little_endian_value(*d)));
    if (std::fabs(offset) > 3.2)
      throw BusToolError(fmt::format("{}'s offset would be {:.3f} rad, beyond +-3.2 rad: is the horn mounted right?",
                                     c.joint_name(j), offset));
    out.joints[j].offset = offset + 0.0;
  }
  if (!silent.empty()) throw BusToolError("no answer from " + silent + ": nothing was written");
  return out;
}

HardwareConfig calibrate_offsets(Ax12Bus& bus, const HardwareConfig& c) {
  HardwareConfig out = c;
  std::string silent;
  for (std::size_t j = 0; j < c.joint_count(); ++j) {
    const auto d = bus.read(c.joints[j].id, a::present_position, 2);
    if (!d) {
      silent += fmt::format("{}{} (servo {})", silent.empty() ? "" : ", ", c.joint_name(j), int(c.joints[j].id));
      continue;
    }
    // angle = direction * (units - 512) * k + offset = 0 in the zero pose
    const double offset = -c.joints[j].direction * robot::ax12::position_rad(word_at(*d, 0));
    if (std::fabs(offset) > 3.2)
      throw BusToolError(fmt::format("{}'s offset would be {:.3f} rad, beyond +-3.2 rad: is the horn mounted right?",
                                     c.joint_name(j), offset));
    out.joints[j].offset = offset + 0.0;  // + 0.0: no "-0" in the file
  }
  if (!silent.empty()) throw BusToolError("no answer from " + silent + ": nothing was written");
  return out;
}

}  // namespace taugait::hardware
