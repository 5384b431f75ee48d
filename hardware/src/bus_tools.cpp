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
// Tools are not in a 25 ms cycle: a generous reply timeout that also covers an untuned USB
// adapter (16 ms) and a servo's factory return delay (0.5 ms).
constexpr auto kToolTimeout = 25ms;
int word_at(const protocol1::Bytes& d, std::size_t i) {
  return d[i] | (d[i + 1] << 8);
}
// After an EEPROM change a servo may take a moment longer than the write's nominal time (and a
// loaded host longer still to hear it): three pings 20 ms apart before calling it gone.
bool answers_soon(Ax12Bus& bus, std::uint8_t id) {
  for (int attempt = 0; attempt < 3; ++attempt) {
    if (bus.ping(id)) return true;
    std::this_thread::sleep_for(20ms);
  }
  return false;
}
}  // namespace

std::uint8_t baud_register(unsigned bps) {
  if (std::find(supported_bauds().begin(), supported_bauds().end(), bps) == supported_bauds().end())
    throw BusToolError(
        fmt::format("{} bps is not a rate the serial port can be set to ({})", bps, supported_bauds_text()));
  const long v = std::lround(2e6 / bps) - 1;
  const double actual = v >= 0 && v <= 254 ? 2e6 / (v + 1) : 0;
  if (v < 0 || v > 254 || std::fabs(actual - bps) > 0.03 * bps)
    throw BusToolError(
        fmt::format("an AX-12A cannot run at {} bps: the nearest it has is {:.0f} bps (register {}), "
                    "more than 3 % off",
                    bps, actual, v));
  return static_cast<std::uint8_t>(v);
}

std::vector<ServoInfo> scan_bus(const std::string& port, std::span<const unsigned> bauds,
                                std::span<const std::uint8_t> ids,
                                const std::function<void(unsigned, std::uint8_t)>& progress) {
  std::vector<ServoInfo> found;
  for (unsigned baud : bauds) {
    SerialPort p(port, baud);
    // A ping's reply is 6 bytes; at 9600 bps that alone is 6 ms on the wire.
    Ax12Bus bus(p, kToolTimeout + std::chrono::microseconds(static_cast<long>(2e7 / baud)));
    for (std::uint8_t id : ids) {
      if (progress) progress(baud, id);
      if (!bus.ping(id)) continue;
      ServoInfo s;
      s.id = id;
      s.baud = baud;
      if (auto d = bus.read(id, a::model_number, 3)) {
        s.model = word_at(*d, 0);
        s.firmware = (*d)[2];
      }
      if (auto d = bus.read(id, a::present_voltage, 2)) {
        s.voltage = (*d)[0] / 10.0;
        s.temperature = (*d)[1];
      }
      found.push_back(s);
    }
  }
  return found;
}

void set_servo_id(Ax12Bus& bus, std::uint8_t from, std::uint8_t to) {
  if (to > protocol1::kMaxServoId) throw BusToolError(fmt::format("id {} is not a servo id (0..253)", int(to)));
  if (from == to) throw BusToolError(fmt::format("servo {} already has id {}", int(from), int(to)));
  if (!bus.ping(from)) throw BusToolError(fmt::format("no servo answers as id {}", int(from)));
  if (bus.ping(to))
    throw BusToolError(
        fmt::format("a servo already answers as id {}: two servos with one id garble every reply; "
                    "renumber or unplug it first",
                    int(to)));
  const std::uint8_t v[] = {to};
  // The servo answers with its new id (or not at all): the reply to this WRITE is not expected.
  bus.transact(protocol1::write(from, a::id, v), to);
  std::this_thread::sleep_for(20ms);  // EEPROM write
  if (!answers_soon(bus, to))
    throw BusToolError(fmt::format("servo {} does not answer as id {} after the change", int(from), int(to)));
  if (bus.ping(from)) throw BusToolError(fmt::format("a servo still answers as id {}", int(from)));
}

void set_servo_baud(const std::string& port, unsigned baud, std::uint8_t id, unsigned new_baud) {
  const std::uint8_t reg = baud_register(new_baud);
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

HardwareConfig calibrate_offsets(Ax12Bus& bus, const HardwareConfig& c) {
  HardwareConfig out = c;
  std::string silent;
  for (std::size_t j = 0; j < robot::kJointCount; ++j) {
    const auto d = bus.read(c.joints[j].id, a::present_position, 2);
    if (!d) {
      silent += fmt::format("{}{} (servo {})", silent.empty() ? "" : ", ", robot::kJointNames[j], int(c.joints[j].id));
      continue;
    }
    // angle = direction * (units - 512) * k + offset = 0 in the zero pose
    const double offset = -c.joints[j].direction * robot::ax12::position_rad(word_at(*d, 0));
    if (std::fabs(offset) > 3.2)
      throw BusToolError(fmt::format("{}'s offset would be {:.3f} rad, beyond +-3.2 rad: is the horn mounted right?",
                                     robot::kJointNames[j], offset));
    out.joints[j].offset = offset + 0.0;  // + 0.0: no "-0" in the file
  }
  if (!silent.empty()) throw BusToolError("no answer from " + silent + ": nothing was written");
  return out;
}

}  // namespace taugait::hardware
