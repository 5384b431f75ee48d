#include <taugait/hardware/virtual_x_bus.hpp>

#include <algorithm>
#include <cmath>

namespace taugait::hardware {

using protocol2::Bytes;
using robot::LoadKind;

namespace {
// Protocol 2.0 error codes (the status packet's error byte, bits 0-6).
constexpr std::uint8_t kInstruction = 0x02, kCrc = 0x03, kRange = 0x04, kLength = 0x05, kLimit = 0x06, kAccess = 0x07,
                       kAlert = 0x80;
constexpr std::uint16_t kEepromEnd = 64;  // EEPROM below, RAM from Torque Enable

bool is_xm(const robot::ServoModel& m) {
  return m.load_kind == LoadKind::current_signed;  // the XM430 has current control; the XL430 does not
}

struct Rule {
  std::uint16_t address;
  std::uint8_t size;
  std::int64_t lo, hi;
};

// The writable registers of a model and their static ranges; goals bounded by a limit register
// are checked against it in VirtualXServo::write.
std::vector<Rule> make_rules(bool xm) {
  std::vector<Rule> r{
      {7, 1, 0, 252},
      {8, 1, 0, 7},
      {9, 1, 0, 254},
      {10, 1, 0, xm ? 5 : 13},
      {11, 1, 0, 16},
      {12, 1, 0, 255},
      {13, 1, 2, 2},
      {20, 4, -1044479, 1044479},
      {24, 4, 0, 1023},
      {31, 1, 0, 100},
      {32, 2, xm ? 95 : 60, xm ? 160 : 140},
      {34, 2, xm ? 95 : 60, xm ? 160 : 140},
      {36, 2, 0, 885},
      {44, 4, 0, 1023},
      {48, 4, 0, 4095},
      {52, 4, 0, 4095},
      {63, 1, 0, 255},
      {64, 1, 0, 1},
      {65, 1, 0, 1},
      {68, 1, 0, 2},
      {76, 2, 0, 16383},
      {78, 2, 0, 16383},
      {80, 2, 0, 16383},
      {82, 2, 0, 16383},
      {84, 2, 0, 16383},
      {88, 2, 0, 16383},
      {90, 2, 0, 16383},
      {98, 1, 0, 127},
      {100, 2, -885, 885},
      {104, 4, -1023, 1023},
      {108, 4, 0, 32767},
      {112, 4, 0, 32767},
      {116, 4, 0, 4095},
  };
  if (xm) {
    r.push_back({38, 2, 0, 1193});
    r.push_back({40, 4, 0, 32767});
    r.push_back({102, 2, -1193, 1193});
  } else {
    r.push_back({60, 1, 0, 3});
  }
  return r;
}

const std::vector<Rule>& rules_of(const robot::ServoModel& m) {
  static const std::vector<Rule> xl = make_rules(false), xm = make_rules(true);
  return is_xm(m) ? xm : xl;
}

const Rule* rule_at(const std::vector<Rule>& rules, std::uint16_t address) {
  for (const Rule& r : rules)
    if (r.address == address) return &r;
  return nullptr;
}

bool operating_mode_exists(const robot::ServoModel& m, std::int64_t mode) {
  if (mode == 1 || mode == 3 || mode == 4 || mode == 16) return true;  // velocity, position, extended, PWM
  return is_xm(m) && (mode == 0 || mode == 5);                         // current, current-based position
}

}  // namespace

VirtualXServo::VirtualXServo(const robot::ServoModel& model, std::uint8_t id) : model_(&model) {
  factory_reset(protocol2::ResetScope::all);
  table_[7] = id;
}

void VirtualXServo::set(std::uint16_t address, std::uint8_t size, std::int64_t v) {
  const auto u = static_cast<std::uint64_t>(v);
  for (std::uint8_t i = 0; i < size; ++i) table_[address + i] = static_cast<std::uint8_t>(u >> (8 * i));
}

std::int64_t VirtualXServo::value(std::uint16_t address, std::uint8_t size) const {
  return protocol2::little_endian_value(std::span<const std::uint8_t>(table_).subspan(address, size));
}

unsigned VirtualXServo::baud() const {
  return kXBaudRates[std::min<std::size_t>(table_[8], kXBaudRates.size() - 1)];
}

void VirtualXServo::factory_reset(protocol2::ResetScope scope) {
  const std::uint8_t id = table_[7], baud = table_[8];
  const bool xm = is_xm(*model_);
  std::fill(table_.begin(), table_.begin() + kEepromEnd, std::uint8_t{0});
  set(0, 2, model_->model_number);
  table_[6] = 45;  // firmware
  table_[7] = 1;
  table_[8] = 1;  // 57 600 bps
  table_[9] = 250;
  table_[11] = 3;  // position control
  table_[12] = 255;
  table_[13] = 2;
  set(24, 4, 10);
  table_[31] = xm ? 80 : 72;
  set(32, 2, xm ? 160 : 140);
  set(34, 2, xm ? 95 : 60);
  set(36, 2, 885);
  if (xm) {
    set(38, 2, 1193);
    set(40, 4, 32767);
  }
  set(44, 4, xm ? 350 : 265);
  set(48, 4, 4095);
  set(52, 4, 0);
  table_[63] = x_error::overheating | x_error::electrical_shock | x_error::overload;  // 52
  if (scope != protocol2::ResetScope::all) table_[7] = id;
  if (scope == protocol2::ResetScope::keep_id_and_baud) table_[8] = baud;
  ram_defaults();
}

void VirtualXServo::ram_defaults() {
  const bool xm = is_xm(*model_);
  std::fill(table_.begin() + kEepromEnd, table_.end(), std::uint8_t{0});
  table_[68] = 2;
  set(76, 2, xm ? 1920 : 1000);
  set(78, 2, 100);
  set(80, 2, xm ? 0 : 4000);
  set(84, 2, xm ? 800 : 640);
  set(100, 2, value(36, 2));
  if (xm) set(102, 2, value(38, 2));
  set(116, 4, std::lround(position_));
  set(132, 4, std::lround(position_));
  set(144, 2, std::lround(voltage_ * 10));
  table_[146] = static_cast<std::uint8_t>(std::clamp(std::lround(temperature_), 0L, 255L));
  registered_.reset();
}

void VirtualXServo::reboot() {
  ram_defaults();  // Hardware Error Status is RAM: cleared
}

std::uint8_t VirtualXServo::write(std::uint16_t address, std::span<const std::uint8_t> data) {
  const std::vector<Rule>& rules = rules_of(*model_);
  if (data.empty()) return kLength;
  if (address + data.size() > kTableSize) return kAccess;
  // Check every register touched before changing any: a refused write changes nothing.
  for (std::size_t i = 0; i < data.size();) {
    const auto addr = static_cast<std::uint16_t>(address + i);
    const Rule* rule = rule_at(rules, addr);
    if (!rule) return kAccess;                            // read-only, reserved, or inside a register
    if (i + rule->size > data.size()) return kLength;     // part of a register
    if (addr < kEepromEnd && table_[64]) return kAccess;  // EEPROM only with torque off
    const std::int64_t v = protocol2::little_endian_value(data.subspan(i, rule->size));
    if (v < rule->lo || v > rule->hi) return kRange;
    if (addr == 11 && !operating_mode_exists(*model_, v)) return kRange;
    if (addr == 116 && (table_[11] == 3) && (v < value(52, 4) || v > value(48, 4))) return kLimit;
    if (addr == 104 && std::llabs(v) > value(44, 4)) return kLimit;
    if (addr == 100 && std::llabs(v) > value(36, 2)) return kLimit;
    i += rule->size;
  }
  const bool torque_on_requested = address <= 64 && address + data.size() > 64 && data[64 - address] == 1;
  const bool latched = (table_[70] & table_[63]) != 0;
  for (std::size_t i = 0; i < data.size(); ++i) table_[address + i] = data[i];
  // A shutdown error holds the torque off until a Reboot.
  if (torque_on_requested && latched) table_[64] = 0;
  if (address < kEepromEnd) eeprom_bytes_written_ += std::min<std::size_t>(data.size(), kEepromEnd - address);
  return 0;
}

std::optional<Bytes> VirtualXServo::read(std::uint16_t address, std::uint16_t length, std::uint8_t* error) const {
  if (length == 0) {
    if (error) *error = kLength;
    return std::nullopt;
  }
  if (address + std::size_t{length} > kTableSize) {
    if (error) *error = kAccess;
    return std::nullopt;
  }
  if (error) *error = 0;
  return Bytes(table_.begin() + address, table_.begin() + address + length);
}

void VirtualXServo::raise(std::uint8_t bits) {
  table_[70] |= bits;
  if (bits & table_[63]) table_[64] = 0;
}

void VirtualXServo::overload() {
  raise(x_error::overload);
}

void VirtualXServo::set_registered(std::uint16_t address, Bytes data) {
  registered_ = {address, std::move(data)};
  table_[69] = 1;
}

bool VirtualXServo::apply_registered() {
  if (!registered_) return false;
  write(registered_->first, registered_->second);
  registered_.reset();
  table_[69] = 0;
  return true;
}

void VirtualXServo::place(double count, std::int64_t goal) {
  position_ = std::clamp(count, 0.0, 4095.0);
  set(132, 4, std::lround(position_));
  set(116, 4, goal);
}

void VirtualXServo::advance(double dt) {
  const bool drives = table_[64] && table_[11] == 3;
  const double full_speed = model_->no_load_speed_rad_s * model_->counts_per_rad;  // counts/s
  const double count_per_s_per_unit = 0.229 / 60 * 4096;
  const auto profile = value(112, 4);
  const double limit = std::min(full_speed, static_cast<double>(value(44, 4)) * count_per_s_per_unit);
  const double max_speed = profile == 0 ? limit : std::min(limit, static_cast<double>(profile) * count_per_s_per_unit);
  double v = 0;
  if (drives && dt > 0) {
    const double goal = static_cast<double>(value(116, 4));
    const double err = goal - position_;
    const double step = std::min(std::fabs(err), max_speed * dt);
    position_ += err >= 0 ? step : -step;
    v = (err >= 0 ? step : -step) / dt;
  }
  const bool moving = std::fabs(v) > 1e-9;
  set(132, 4, std::lround(std::clamp(position_, 0.0, 4095.0)));
  set(140, 4, value(116, 4));
  set(128, 4, std::lround(v / count_per_s_per_unit));
  const double err = std::fabs(static_cast<double>(value(116, 4)) - position_);
  const double share = drives ? std::min(1.0, err * 0.002 + (moving ? 0.1 : 0.0)) : 0.0;  // of stall torque
  const double load = model_->load_kind == LoadKind::current_signed
                          ? share * 1.5 / model_->load_unit  // ~1.5 A at stall
                          : share / model_->load_unit;
  set(126, 2, std::lround(v < 0 ? -load : load));
  table_[122] = moving ? 1 : 0;
  table_[123] = moving ? 0x02 : 0x01;  // profile ongoing / in position
  temperature_ += dt * ((moving ? 0.5 : 0.0) - (temperature_ - 32) / 60.0);
  table_[146] = static_cast<std::uint8_t>(std::clamp(std::lround(temperature_), 0L, 255L));
  set(144, 2, std::lround(voltage_ * 10));
  set(120, 2, (value(120, 2) + std::lround(dt * 1000)) % 32768);
  // The alarms: a condition selected in Shutdown latches (and turns torque off) until a Reboot;
  // an unselected one is reported while it lasts.
  const double volts = voltage_ * 10;
  const bool voltage_bad = volts < static_cast<double>(value(34, 2)) || volts > static_cast<double>(value(32, 2));
  const bool hot = table_[146] > table_[31];
  const std::uint8_t now =
      static_cast<std::uint8_t>((voltage_bad ? x_error::input_voltage : 0) | (hot ? x_error::overheating : 0));
  const std::uint8_t latched = table_[70] & table_[63];
  table_[70] = static_cast<std::uint8_t>(latched | (now & ~table_[63]));
  if (now & table_[63]) raise(now & table_[63]);
}

VirtualXBus::VirtualXBus(const robot::ServoModel& model, const std::vector<std::uint8_t>& ids, std::uint64_t seed)
    : rng_(seed) {
  for (auto id : ids) servos_.emplace_back(model, id);
}

VirtualXServo* VirtualXBus::servo(std::uint8_t id) {
  for (auto& s : servos_)
    if (s.id() == id) return &s;
  return nullptr;
}

void VirtualXBus::advance(double dt) {
  for (auto& s : servos_) s.advance(dt);
}

bool VirtualXBus::hears(const VirtualXServo& s) const {
  return line_baud_ == 0 || std::fabs(double(s.baud()) - line_baud_) <= 0.03 * line_baud_;
}

bool VirtualXBus::answers(const VirtualXServo& s) const {
  return !faults_.silent.count(s.id()) && hears(s);
}

Bytes VirtualXBus::receive(std::span<const std::uint8_t> bytes) {
  decoder_.feed(bytes);
  Bytes out;
  last_delays_us_ = 0;
  for (;;) {
    bool bad = false;
    std::uint8_t bad_id = 0;
    auto p = decoder_.next(&bad, &bad_id);
    if (bad) {
      VirtualXServo* s = servo(bad_id);
      if (s && answers(*s)) reply(*s, kCrc, {}, Answering::other, out);
    }
    if (!p) break;
    if (p->instruction == static_cast<std::uint8_t>(protocol2::Instruction::status)) continue;  // another's reply
    handle(*p, out);
  }
  return out;
}

void VirtualXBus::reply(VirtualXServo& s, std::uint8_t error, std::span<const std::uint8_t> params, Answering what,
                        Bytes& out) {
  // Status Return Level: 0 answers Ping only, 1 Ping and the reads, 2 everything.
  const std::uint8_t level = s.status_return_level();
  if (level == 0 && what != Answering::ping) return;
  if (level == 1 && what == Answering::other) return;
  std::bernoulli_distribution drop(faults_.drop_reply), corrupt(faults_.corrupt_reply);
  if (faults_.drop_reply > 0 && drop(rng_)) return;
  const std::uint8_t alert = s.hardware_error() ? kAlert : 0;
  Bytes packet = protocol2::status_packet(s.id(), static_cast<std::uint8_t>(error | alert), params);
  if (faults_.corrupt_reply > 0 && corrupt(rng_)) packet.back() ^= 0x5A;
  out.insert(out.end(), packet.begin(), packet.end());
  last_delays_us_ += s.return_delay_us();
}

namespace {

// The little-endian 16-bit parameter at byte i.
std::uint16_t u16(std::span<const std::uint8_t> params, std::size_t i) {
  return static_cast<std::uint16_t>(params[i] | (params[i + 1] << 8));
}

}  // namespace

void VirtualXBus::ping_reply(VirtualXServo& s, Bytes& out) {
  const std::uint16_t model = s.model().model_number;
  const std::uint8_t info[] = {static_cast<std::uint8_t>(model & 0xFF), static_cast<std::uint8_t>(model >> 8),
                               static_cast<std::uint8_t>(s.value(6, 1))};
  reply(s, 0, info, Answering::ping, out);
}

void VirtualXBus::read_reply(VirtualXServo& s, std::uint16_t address, std::uint16_t length, Bytes& out) {
  std::uint8_t error = 0;
  const auto data = s.read(address, length, &error);
  reply(s, error, data ? std::span<const std::uint8_t>(*data) : std::span<const std::uint8_t>{}, Answering::read, out);
}

void VirtualXBus::handle(const protocol2::InstructionPacket& p, Bytes& out) {
  ++handled_;
  if (p.id == protocol2::kBroadcastId) return handle_broadcast(p, out);
  VirtualXServo* s = servo(p.id);
  if (!s || !answers(*s)) return;
  handle_one(*s, p, out);
}

void VirtualXBus::handle_broadcast(const protocol2::InstructionPacket& p, Bytes& out) {
  using I = protocol2::Instruction;
  const std::span<const std::uint8_t> params(p.params);
  switch (static_cast<I>(p.instruction)) {
    case I::ping: {  // every servo answers, in order of id
      std::vector<VirtualXServo*> order;
      for (auto& s : servos_)
        if (answers(s)) order.push_back(&s);
      std::sort(order.begin(), order.end(), [](auto* a, auto* b) { return a->id() < b->id(); });
      for (auto* s : order) ping_reply(*s, out);
      return;
    }
    case I::sync_read: {
      if (params.size() < 4) return;
      const std::uint16_t address = u16(params, 0), length = u16(params, 2);
      for (std::size_t i = 4; i < params.size(); ++i)
        if (VirtualXServo* s = servo(params[i]); s && answers(*s)) read_reply(*s, address, length, out);
      return;
    }
    case I::bulk_read:
      for (std::size_t i = 0; i + 5 <= params.size(); i += 5)
        if (VirtualXServo* s = servo(params[i]); s && answers(*s))
          read_reply(*s, u16(params, i + 1), u16(params, i + 3), out);
      return;
    case I::sync_write: {
      if (params.size() < 4) return;
      const std::uint16_t address = u16(params, 0), length = u16(params, 2);
      if (length == 0) return;
      for (std::size_t i = 4; i + 1 + length <= params.size(); i += 1u + length)
        if (VirtualXServo* s = servo(params[i]); s && hears(*s)) s->write(address, params.subspan(i + 1, length));
      return;
    }
    case I::bulk_write:
      for (std::size_t i = 0; i + 5 <= params.size();) {
        const std::uint16_t length = u16(params, i + 3);
        if (i + 5 + length > params.size()) return;
        if (VirtualXServo* s = servo(params[i]); s && hears(*s))
          s->write(u16(params, i + 1), params.subspan(i + 5, length));
        i += 5u + length;
      }
      return;
    case I::write:
      if (params.size() < 3) return;
      for (auto& s : servos_)
        if (hears(s)) s.write(u16(params, 0), params.subspan(2));
      return;
    case I::action:
      for (auto& s : servos_)
        if (hears(s)) s.apply_registered();
      return;
    case I::reboot:
      for (auto& s : servos_)
        if (hears(s)) s.reboot();
      return;
    default: return;  // broadcasts are not answered
  }
}

void VirtualXBus::handle_one(VirtualXServo& s, const protocol2::InstructionPacket& p, Bytes& out) {
  using I = protocol2::Instruction;
  const std::span<const std::uint8_t> params(p.params);
  switch (static_cast<I>(p.instruction)) {
    case I::ping: return ping_reply(s, out);
    case I::read:
      if (params.size() != 4) return reply(s, kLength, {}, Answering::read, out);
      return read_reply(s, u16(params, 0), u16(params, 2), out);
    case I::write:
      if (params.size() < 3) return reply(s, kLength, {}, Answering::other, out);
      return reply(s, s.write(u16(params, 0), params.subspan(2)), {}, Answering::other, out);
    case I::reg_write:
      if (params.size() < 3) return reply(s, kLength, {}, Answering::other, out);
      s.set_registered(u16(params, 0), Bytes(params.begin() + 2, params.end()));
      return reply(s, 0, {}, Answering::other, out);
    case I::action: s.apply_registered(); return reply(s, 0, {}, Answering::other, out);
    case I::factory_reset: {
      if (params.size() != 1) return reply(s, kLength, {}, Answering::other, out);
      const auto scope = static_cast<protocol2::ResetScope>(params[0]);
      if (scope != protocol2::ResetScope::all && scope != protocol2::ResetScope::keep_id &&
          scope != protocol2::ResetScope::keep_id_and_baud)
        return reply(s, kRange, {}, Answering::other, out);
      reply(s, 0, {}, Answering::other, out);  // answers first, then resets (the reply goes out at the old id and rate)
      s.factory_reset(scope);
      return;
    }
    case I::reboot:
      reply(s, 0, {}, Answering::other, out);
      s.reboot();
      return;
    default: return reply(s, kInstruction, {}, Answering::other, out);
  }
}

}  // namespace taugait::hardware
