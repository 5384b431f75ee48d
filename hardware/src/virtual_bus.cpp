#include <taugait/hardware/virtual_bus.hpp>

#include <algorithm>
#include <cmath>

namespace taugait::hardware {

namespace a = ax12_address;
using protocol1::Bytes;

namespace {
constexpr std::uint8_t kVoltage = 0x01, kRange = 0x08, kChecksum = 0x10, kInstruction = 0x40, kAngleLimit = 0x02,
                       kOverheat = 0x04, kOverload = 0x20;
constexpr std::size_t kGoalLog = 4096;
constexpr double kUnitsPerSecondAtFullSpeed = 6.18 / 0.005118;  // 59 rpm in position units

// Valid values of each writable register (inclusive); absent = read-only.
struct Rule {
  unsigned lo, hi;
  int size;
};
const std::map<std::uint8_t, Rule>& rules() {
  static const std::map<std::uint8_t, Rule> r{
      {a::id, {0, 253, 1}},
      {a::baud_rate, {0, 254, 1}},
      {a::return_delay, {0, 254, 1}},
      {a::cw_limit, {0, 1023, 2}},
      {a::ccw_limit, {0, 1023, 2}},
      {a::temperature_limit, {0, 150, 1}},
      {a::min_voltage, {50, 250, 1}},
      {a::max_voltage, {50, 250, 1}},
      {a::max_torque, {0, 1023, 2}},
      {a::status_return_level, {0, 2, 1}},
      {a::alarm_led, {0, 127, 1}},
      {a::shutdown, {0, 127, 1}},
      {a::torque_enable, {0, 1, 1}},
      {a::led, {0, 1, 1}},
      {a::cw_margin, {0, 255, 1}},
      {a::ccw_margin, {0, 255, 1}},
      {a::cw_slope, {1, 254, 1}},
      {a::ccw_slope, {1, 254, 1}},
      {a::goal_position, {0, 1023, 2}},
      {a::moving_speed, {0, 1023, 2}},
      {a::torque_limit, {0, 1023, 2}},
      {a::lock, {0, 1, 1}},
      {a::punch, {0, 1023, 2}},
  };
  return r;
}
}  // namespace

VirtualServo::VirtualServo(std::uint8_t id) {
  reset();
  table_[a::id] = id;
}

void VirtualServo::set_word(std::uint8_t address, unsigned v) {
  table_[address] = static_cast<std::uint8_t>(v & 0xFF);
  table_[address + 1u] = static_cast<std::uint8_t>(v >> 8);
}

void VirtualServo::reset() {
  const std::uint8_t id = table_[a::id] ? table_[a::id] : 1;
  table_.fill(0);
  set_word(a::model_number, 12);
  table_[a::firmware] = 24;
  table_[a::id] = id;
  table_[a::baud_rate] = 1;
  table_[a::return_delay] = 250;
  set_word(a::cw_limit, 0);
  set_word(a::ccw_limit, 1023);
  table_[a::temperature_limit] = 70;
  table_[a::min_voltage] = 60;
  table_[a::max_voltage] = 140;
  set_word(a::max_torque, 1023);
  table_[a::status_return_level] = 2;
  table_[a::alarm_led] = 36;
  table_[a::shutdown] = 36;
  table_[a::cw_margin] = table_[a::ccw_margin] = 1;
  table_[a::cw_slope] = table_[a::ccw_slope] = 32;
  set_word(a::goal_position, static_cast<unsigned>(std::lround(position_)));
  set_word(a::torque_limit, 1023);
  set_word(a::present_position, static_cast<unsigned>(std::lround(position_)));
  table_[a::present_voltage] = 120;
  table_[a::present_temperature] = static_cast<std::uint8_t>(std::lround(temperature_));
  set_word(a::punch, 32);
  overloaded_ = false;
}

std::uint8_t VirtualServo::write(std::uint8_t address, std::span<const std::uint8_t> data) {
  if (address + data.size() > a::table_size) return kRange;
  // Check every register touched before changing any (a rejected write changes nothing).
  for (std::size_t i = 0; i < data.size();) {
    const std::uint8_t addr = static_cast<std::uint8_t>(address + i);
    auto it = rules().find(addr);
    if (it == rules().end()) return kRange;  // read-only or reserved
    const auto& rule = it->second;
    if (rule.size == 2 && i + 1 >= data.size()) return kRange;  // half a word
    const unsigned v = rule.size == 2 ? data[i] | (data[i + 1] << 8) : data[i];
    if (v < rule.lo || v > rule.hi) return kRange;
    if (table_[a::lock] && addr < 24) return kRange;  // EEPROM locked
    i += static_cast<std::size_t>(rule.size);
  }
  for (std::size_t i = 0; i < data.size(); ++i) table_[address + i] = data[i];
  if (address < 24) eeprom_bytes_written_ += std::min<std::size_t>(data.size(), 24u - address);
  if (address <= a::goal_position + 1 && address + data.size() > a::goal_position && goal_writes_.size() < kGoalLog)
    goal_writes_.push_back({word(a::goal_position), word(a::moving_speed), table_[a::torque_enable] != 0});
  if (address <= a::torque_limit + 1 && address + data.size() > a::torque_limit && word(a::torque_limit) > 0)
    overloaded_ = false;
  return 0;
}

std::optional<Bytes> VirtualServo::read(std::uint8_t address, std::uint8_t length) const {
  if (length == 0 || address + static_cast<std::size_t>(length) > a::table_size) return std::nullopt;
  return Bytes(table_.begin() + address, table_.begin() + address + length);
}

std::uint8_t VirtualServo::status_error() const {
  std::uint8_t e = 0;
  const unsigned goal = word(a::goal_position);
  if (goal < word(a::cw_limit) || goal > word(a::ccw_limit)) e |= kAngleLimit;
  if (overloaded_) e |= kOverload;
  if (table_[a::present_temperature] > table_[a::temperature_limit]) e |= kOverheat;
  const std::uint8_t v = table_[a::present_voltage];
  if (v < table_[a::min_voltage] || v > table_[a::max_voltage]) e |= kVoltage;
  return e;
}

void VirtualServo::place(double units, unsigned goal) {
  position_ = std::clamp(units, 0.0, 1023.0);
  set_word(a::present_position, static_cast<unsigned>(std::lround(position_)));
  set_word(a::goal_position, goal);
}

void VirtualServo::overload() {
  set_word(a::torque_limit, 0);
  overloaded_ = true;
}

void VirtualServo::set_registered(std::uint8_t address, Bytes data) {
  registered_ = {address, std::move(data)};
  table_[a::registered] = 1;
}

void VirtualServo::apply_registered() {
  if (!registered_) return;
  write(registered_->first, registered_->second);
  registered_.reset();
  table_[a::registered] = 0;
}

void VirtualServo::advance(double dt) {
  const bool drives = table_[a::torque_enable] && word(a::torque_limit) > 0;
  const double goal = std::clamp<double>(word(a::goal_position), word(a::cw_limit), word(a::ccw_limit));
  const unsigned speed_reg = word(a::moving_speed);
  const double max_speed = speed_reg == 0
                               ? kUnitsPerSecondAtFullSpeed
                               : std::min(kUnitsPerSecondAtFullSpeed, speed_reg * 0.111 * 6.2832 / 60 / 0.005118);
  double v = 0;
  if (drives) {
    const double err = goal - position_;
    const double step = std::min(std::fabs(err), max_speed * dt);
    v = (err >= 0 ? step : -step) / dt;
    position_ += err >= 0 ? step : -step;
  }
  const bool moving = std::fabs(v) > 1e-9;
  set_word(a::present_position, static_cast<unsigned>(std::clamp(std::lround(position_), 0L, 1023L)));
  // Present Speed and Load: magnitude in bits 0-9, direction in bit 10 (CW = 1).
  const unsigned speed_units = static_cast<unsigned>(std::min(1023.0, std::fabs(v) / (0.111 * 6.2832 / 60 / 0.005118)));
  set_word(a::present_speed, speed_units | (v < 0 ? 1024u : 0u));
  const unsigned load =
      drives ? static_cast<unsigned>(std::min(1023.0, std::fabs(goal - position_) * 8 + (moving ? 100 : 0))) : 0;
  set_word(a::present_load, load | (v < 0 ? 1024u : 0u));
  table_[a::moving] = moving ? 1 : 0;
  temperature_ += dt * ((moving ? 0.5 : 0.0) - (temperature_ - 32) / 60.0);
  table_[a::present_temperature] = static_cast<std::uint8_t>(std::clamp(std::lround(temperature_), 0L, 99L));
  // Alarm shutdown: a condition selected in Shutdown (18) sets Torque Limit to 0; the servo goes
  // limp but still answers with the bit set.
  if ((status_error() & table_[a::shutdown] & (kVoltage | kOverheat | kAngleLimit)) && word(a::torque_limit) > 0)
    set_word(a::torque_limit, 0);
}

bool VirtualBus::hears(const VirtualServo& s) const {
  // A UART takes bytes within about 3 % of its own rate (57 600 against the servo's 57 142 works).
  return line_baud_ == 0 || std::fabs(double(s.baud()) - line_baud_) <= 0.03 * line_baud_;
}

VirtualBus::VirtualBus(const std::vector<std::uint8_t>& ids, std::uint64_t seed) : rng_(seed) {
  for (auto id : ids) servos_.emplace_back(id);
}

VirtualServo* VirtualBus::servo(std::uint8_t id) {
  // By the ID register, not by the id it was made with: `bus set-id` renumbers servos.
  for (auto& s : servos_)
    if (s.id() == id) return &s;
  return nullptr;
}

void VirtualBus::advance(double dt) {
  for (auto& s : servos_) s.advance(dt);
}

Bytes VirtualBus::receive(std::span<const std::uint8_t> bytes) {
  decoder_.feed(bytes);
  Bytes out;
  last_delays_us_ = 0;
  for (;;) {
    bool bad = false;
    std::uint8_t bad_id = 0;
    auto p = decoder_.next(&bad, &bad_id);
    if (bad) {
      VirtualServo* s = servo(bad_id);
      if (s && !faults_.silent.count(bad_id) && hears(*s)) reply(*s, kChecksum, {}, false, out);
    }
    if (!p) break;
    handle(*p, out);
  }
  return out;
}

void VirtualBus::reply(VirtualServo& s, std::uint8_t error, std::span<const std::uint8_t> params, bool is_ping_or_read,
                       Bytes& out) {
  const std::uint8_t level = s.read(a::status_return_level, 1)->front();
  // Status Return Level: 0 answers PING only, 1 PING and READ, 2 everything.
  if (level == 0 && !(is_ping_or_read && params.empty())) return;
  if (level == 1 && !is_ping_or_read) return;
  std::bernoulli_distribution drop(faults_.drop_reply), corrupt(faults_.corrupt_reply);
  if (faults_.drop_reply > 0 && drop(rng_)) return;
  Bytes packet = protocol1::status_packet(s.id(), static_cast<std::uint8_t>(error | s.status_error()), params);
  if (faults_.corrupt_reply > 0 && corrupt(rng_)) packet.back() ^= 0x5A;
  out.insert(out.end(), packet.begin(), packet.end());
  last_delays_us_ += 2u * s.read(a::return_delay, 1)->front();
}

void VirtualBus::handle(const protocol1::InstructionPacket& p, Bytes& out) {
  ++handled_;
  using I = protocol1::Instruction;
  const auto inst = static_cast<I>(p.instruction);
  if (p.id == protocol1::kBroadcastId) {  // broadcasts are never answered
    if (inst == I::sync_write && p.params.size() >= 2) {
      const std::uint8_t address = p.params[0], length = p.params[1];
      for (std::size_t i = 2; i + length < p.params.size() + 1 && i + 1 + length <= p.params.size(); i += 1 + length) {
        if (VirtualServo* s = servo(p.params[i]); s && hears(*s)) {
          s->write(address, std::span<const std::uint8_t>(p.params).subspan(i + 1, length));
        }
      }
    } else if (inst == I::write && !p.params.empty()) {
      for (auto& s : servos_)
        if (hears(s)) s.write(p.params[0], std::span<const std::uint8_t>(p.params).subspan(1));
    } else if (inst == I::action) {
      for (auto& s : servos_)
        if (hears(s)) s.apply_registered();
    }
    return;
  }
  VirtualServo* s = servo(p.id);
  if (!s || faults_.silent.count(p.id) || !hears(*s)) return;
  switch (inst) {
    case I::ping: reply(*s, 0, {}, true, out); return;
    case I::read: {
      if (p.params.size() != 2) return reply(*s, kInstruction, {}, true, out);
      const auto data = s->read(p.params[0], p.params[1]);
      if (!data) return reply(*s, kRange, {}, true, out);
      return reply(*s, 0, *data, true, out);
    }
    case I::write:
      if (p.params.size() < 2) return reply(*s, kInstruction, {}, false, out);
      return reply(*s, s->write(p.params[0], std::span<const std::uint8_t>(p.params).subspan(1)), {}, false, out);
    case I::reg_write:
      if (p.params.size() < 2) return reply(*s, kInstruction, {}, false, out);
      s->set_registered(p.params[0], Bytes(p.params.begin() + 1, p.params.end()));
      return reply(*s, 0, {}, false, out);
    case I::action: s->apply_registered(); return reply(*s, 0, {}, false, out);
    case I::reset: s->reset(); return reply(*s, 0, {}, false, out);
    default: return reply(*s, kInstruction, {}, false, out);
  }
}

}  // namespace taugait::hardware
