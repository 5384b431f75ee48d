#include <taugait/hardware/ax12_robot.hpp>

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <span>

#include <taugait/hardware/control_table.hpp>
#include <taugait/robot/ax12_units.hpp>

namespace taugait::hardware {

namespace a = ax12_address;
namespace units = robot::ax12;
namespace flags = robot::flags;

namespace {
constexpr double kDegPerRad = 180.0 / 3.14159265358979323846;
// One READ of Return Delay .. Present Temperature (5..43): the EEPROM values we manage, whether
// torque is on, the goal the servo holds and where it is — what start-up must know before it
// writes anything. (One transaction: on an untuned USB adapter each costs 16 ms.)
constexpr std::uint8_t kProbeFrom = a::return_delay, kProbeLength = a::present_temperature - a::return_delay + 1;
std::uint8_t lo8(unsigned v) {
  return static_cast<std::uint8_t>(v & 0xFF);
}
std::uint8_t hi8(unsigned v) {
  return static_cast<std::uint8_t>((v >> 8) & 0xFF);
}
}  // namespace

Ax12Robot::Ax12Robot(Ax12Bus& bus, HardwareConfig config, Now now)
    : bus_(bus), c_(std::move(config)), now_(std::move(now)) {
  phase_.fill(ServoPhase::not_started);
  last_.error_flags.fill(flags::not_started | flags::no_response);
}

int Ax12Robot::units_of(std::size_t j, double rad) const {
  return units::position_units(c_.joints[j].direction * (rad - c_.joints[j].offset));
}
double Ax12Robot::rad_of(std::size_t j, int u) const {
  return c_.joints[j].direction * units::position_rad(u) + c_.joints[j].offset;
}
std::string Ax12Robot::name(std::size_t j) const {
  return fmt::format("joint {} ({}, servo {})", j, robot::kJointNames[j], int(c_.joints[j].id));
}
std::pair<int, int> Ax12Robot::limit_units(std::size_t j) const {
  const int a1 = units_of(j, -c_.limit(j)), a2 = units_of(j, c_.limit(j));
  return {std::min(a1, a2), std::max(a1, a2)};
}

std::vector<std::string> Ax12Robot::take_events() {
  std::vector<std::string> e;
  e.swap(events_);
  return e;
}

void Ax12Robot::set_reads_per_cycle(std::size_t n) {
  reads_per_cycle_ = std::clamp<std::size_t>(n, 1, robot::kJointCount);
}

bool Ax12Robot::probe(std::size_t j) {
  const auto d = bus_.read(c_.joints[j].id, kProbeFrom, kProbeLength);
  if (!d) return false;
  const auto at = [&](std::uint8_t address) { return (*d)[address - kProbeFrom]; };
  const auto word = [&](std::uint8_t address) { return at(address) | (at(address + 1) << 8); };
  present_units_[j] = word(a::present_position);
  eeprom_[j] = {at(a::return_delay), word(a::cw_limit), word(a::ccw_limit)};
  last_.position[j] = rad_of(j, present_units_[j]);
  last_.voltage[j] = at(a::present_voltage) / 10.0;
  last_.temperature[j] = at(a::present_temperature);
  last_answer_[j] = now_();
  return true;
}

bool Ax12Robot::bring_up(std::size_t j, std::vector<std::string>& notes) {
  const auto id = c_.joints[j].id;
  const auto [lo, hi] = limit_units(j);
  // EEPROM: compare what probe() read, write only what differs (its write cycles are limited).
  const Eeprom& e = eeprom_[j];
  const bool delay = e.return_delay != 0, limits = e.cw_limit != lo || e.ccw_limit != hi;
  const std::uint8_t wanted[] = {0, lo8(static_cast<unsigned>(lo)), hi8(static_cast<unsigned>(lo)),
                                 lo8(static_cast<unsigned>(hi)), hi8(static_cast<unsigned>(hi))};
  if (delay || limits) {
    const std::span<const std::uint8_t> bytes = delay && limits ? std::span(wanted)
                                                : delay         ? std::span(wanted).first(1)
                                                                : std::span(wanted).subspan(1);
    if (!bus_.write(id, delay ? a::return_delay : a::cw_limit, bytes)) return false;
    eeprom_bytes_ += bytes.size();
    eeprom_[j] = {0, lo, hi};
    if (delay) notes.push_back(fmt::format("{}: return delay {} us -> 0", name(j), 2 * e.return_delay));
    if (limits)
      notes.push_back(fmt::format("{}: angle limits {}..{} -> {}..{} units", name(j), e.cw_limit, e.ccw_limit, lo, hi));
  }
  // RAM (no wear), one WRITE of 26..35: compliance, the goal where the servo is (or the nearest
  // limit, approached at the ramp speed), Moving Speed = the ramp speed, Torque Limit. Only then
  // torque on.
  const int here = present_units_[j];
  const int goal = std::clamp(here, lo, hi);
  if (goal != here)
    notes.push_back(
        fmt::format("{} is at {:.1f} deg, outside its limits of +-{:.1f} deg: it goes to the limit at {} rad/s",
                    name(j), rad_of(j, here) * kDegPerRad, c_.limit(j) * kDegPerRad, c_.ramp_speed));
  const unsigned speed = static_cast<unsigned>(units::speed_units(c_.ramp_speed));
  const unsigned torque = static_cast<unsigned>(c_.torque_limit);
  const auto margin = static_cast<std::uint8_t>(c_.compliance_margin);
  const auto slope = static_cast<std::uint8_t>(c_.compliance_slope);
  const std::uint8_t ram[] = {margin,
                              margin,
                              slope,
                              slope,
                              lo8(static_cast<unsigned>(goal)),
                              hi8(static_cast<unsigned>(goal)),
                              lo8(speed),
                              hi8(speed),
                              lo8(torque),
                              hi8(torque)};
  const std::uint8_t on[] = {1};
  if (!bus_.write(id, a::cw_margin, ram) || !bus_.write(id, a::torque_enable, on)) return false;
  phase_[j] = ServoPhase::running;
  last_answer_[j] = now_();
  // The ramp covers at least the way back from outside the limits.
  const double way = std::fabs(rad_of(j, goal) - rad_of(j, here)) / c_.ramp_speed;
  ramp_until_[j] =
      now_() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(std::max(c_.ramp_time, way)));
  last_.error_flags[j] = 0;
  return true;
}

StartReport Ax12Robot::start(const Sleep& sleep) {
  StartReport r;
  const auto t0 = now_();
  const auto deadline =
      t0 + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(c_.startup_timeout));
  const std::size_t eeprom_before = eeprom_bytes_;
  // Until every servo is started or the time is up: a servo is started only after its position
  // was read, and a failed step (a lost reply) is tried again from the read.
  // startup_timeout bounds the wait for servos that do not answer, not the work on those that do.
  for (;;) {
    bool progress = false;
    for (std::size_t j = 0; j < robot::kJointCount; ++j)
      if (phase_[j] == ServoPhase::not_started && probe(j)) progress |= bring_up(j, r.notes);
    const bool all = std::all_of(phase_.begin(), phase_.end(), [](ServoPhase p) { return p == ServoPhase::running; });
    if (all || (!progress && now_() >= deadline)) break;
    if (!progress) sleep(std::chrono::milliseconds(20));
  }
  for (std::size_t j = 0; j < robot::kJointCount; ++j) {
    if (phase_[j] == ServoPhase::running) continue;
    r.missing.push_back(j);
    last_.error_flags[j] = flags::not_started | flags::no_response;
  }
  r.eeprom_bytes = eeprom_bytes_ - eeprom_before;
  r.took = std::chrono::duration_cast<std::chrono::microseconds>(now_() - t0);
  return r;
}

void Ax12Robot::write(const robot::JointTargets& t) {
  std::vector<protocol1::SyncEntry> entries;
  const auto now = now_();
  const unsigned ramp = static_cast<unsigned>(units::speed_units(c_.ramp_speed));
  for (std::size_t j = 0; j < robot::kJointCount; ++j) {
    if (phase_[j] != ServoPhase::running) continue;  // no goal for a servo we have not started
    const double goal = std::clamp(t.position[j], -c_.limit(j), c_.limit(j));
    clamped_[j] = goal != t.position[j];
    const unsigned u = static_cast<unsigned>(units_of(j, goal));
    unsigned speed = t.speed ? static_cast<unsigned>(units::speed_units((*t.speed)[j])) : 0;  // 0 = full speed
    if (now < ramp_until_[j]) speed = speed == 0 ? ramp : std::min(speed, ramp);
    entries.push_back({c_.joints[j].id, {lo8(u), hi8(u), lo8(speed), hi8(speed)}});
  }
  if (!entries.empty()) bus_.sync_write(a::goal_position, 4, entries);  // goal + moving speed
  last_.command_seq = t.seq;
}

Ax12Robot::Clock::time_point Ax12Robot::last_answer() const {
  return *std::max_element(last_answer_.begin(), last_answer_.end());
}

std::uint16_t Ax12Robot::alarm_flag(std::size_t j) const {
  std::uint16_t f = 0;
  for (const auto& a : alarms_)
    if (a.joint == j) f |= a.flag;
  return f;
}

void Ax12Robot::raise_alarm(std::size_t j, std::uint16_t flag, std::string why) {
  const std::uint8_t off[] = {0};
  bus_.write(c_.joints[j].id, a::torque_enable, off);  // best effort: the servo may be the problem
  phase_[j] = ServoPhase::alarm;
  events_.push_back(fmt::format("alarm: {} {}: torque off", name(j), why));
  alarms_.push_back({j, flag, std::move(why)});
}

void Ax12Robot::read_running(std::size_t j) {
  protocol1::ErrorFlags e;
  const auto now = now_();
  const auto data = bus_.read(c_.joints[j].id, a::present_position, 8, &e);  // position .. temperature
  const std::uint16_t clamped = clamped_[j] ? flags::command_clamped : 0;
  if (!data) {
    last_.error_flags[j] =
        static_cast<std::uint16_t>((last_.error_flags[j] & ~flags::command_clamped) | clamped | flags::no_response);
    // Silent for rejoin_after, or for three of its own readings when a slow bus reads it rarely.
    const double cycles_per_reading = std::ceil(double(robot::kJointCount) / double(reads_per_cycle_));
    const double allowed = std::max(c_.rejoin_after, 3 * cycles_per_reading / c_.cycle_rate);
    if (phase_[j] == ServoPhase::running && now - last_answer_[j] > std::chrono::duration<double>(allowed)) {
      phase_[j] = ServoPhase::not_started;  // its position is unknown now: start it again when it answers
      events_.push_back(fmt::format("{} has not answered for {:.2f} s: no goals until it answers and is restarted",
                                    name(j), std::chrono::duration<double>(now - last_answer_[j]).count()));
    }
    return;
  }
  last_answer_[j] = now;
  const auto& d = *data;
  const int pos = d[0] | (d[1] << 8), speed = d[2] | (d[3] << 8), load = d[4] | (d[5] << 8);
  present_units_[j] = pos;
  last_.position[j] = rad_of(j, pos);
  const double sign = (speed & 1024) ? -1.0 : 1.0;
  last_.velocity[j] = c_.joints[j].direction * sign * units::speed_rad(speed & 1023);
  last_.load[j] = c_.joints[j].direction * ((load & 1024) ? -1.0 : 1.0) * 1.5 * (load & 1023) / 1023.0;
  last_.voltage[j] = d[6] / 10.0;
  last_.temperature[j] = d[7];
  std::uint16_t f = static_cast<std::uint16_t>(clamped | e.bits);
  if (phase_[j] == ServoPhase::off) f |= flags::torque_off;
  if (phase_[j] == ServoPhase::alarm) {
    last_.error_flags[j] = static_cast<std::uint16_t>(f | flags::torque_off | alarm_flag(j));
    return;
  }
  if (d[7] > c_.max_temperature || e.overheating())
    raise_alarm(j, flags::overheat,
                fmt::format("at {} deg C (limit {} deg C{})", int(d[7]), c_.max_temperature,
                            e.overheating() ? ", the servo's own overheat alarm" : ""));
  else if (last_.voltage[j] < c_.min_voltage || last_.voltage[j] > c_.max_voltage || e.input_voltage())
    raise_alarm(
        j, flags::voltage,
        fmt::format("supply {:.1f} V (allowed {:.1f}..{:.1f} V)", last_.voltage[j], c_.min_voltage, c_.max_voltage));
  else if (e.overload() && now - last_recovery_[j] > std::chrono::seconds(1)) {
    auto& times = overloads_[j];
    times.push_back(now);
    while (!times.empty() && now - times.front() > std::chrono::duration<double>(c_.overload_alarm_window))
      times.pop_front();
    if (static_cast<int>(times.size()) >= c_.overload_alarm_count) {
      raise_alarm(j, flags::overload,
                  fmt::format("overloaded {} times within {} s", times.size(), c_.overload_alarm_window));
    } else {
      last_recovery_[j] = now;
      if (bus_.write_word(c_.joints[j].id, a::torque_limit, static_cast<unsigned>(c_.torque_limit))) ++recoveries_;
    }
  }
  if (phase_[j] == ServoPhase::alarm) f |= static_cast<std::uint16_t>(flags::torque_off | alarm_flag(j));
  last_.error_flags[j] = f;
}

robot::RobotState Ax12Robot::read() {
  for (std::size_t k = 0; k < reads_per_cycle_; ++k) {
    const std::size_t j = next_read_;
    next_read_ = (next_read_ + 1) % robot::kJointCount;
    if (phase_[j] != ServoPhase::not_started) {
      read_running(j);
      continue;
    }
    last_.error_flags[j] = flags::not_started | flags::no_response;
    std::vector<std::string> notes;
    if (probe(j) && bring_up(j, notes)) {
      for (auto& n : notes) events_.push_back(std::move(n));
      events_.push_back(fmt::format("{} answers: started at {:.3f} rad (goal = its position, then torque on)", name(j),
                                    last_.position[j]));
    }
  }
  return last_;
}

void Ax12Robot::torque_off() {
  std::vector<protocol1::SyncEntry> entries;
  for (const auto& j : c_.joints) entries.push_back({j.id, {0}});
  bus_.sync_write(a::torque_enable, 1, entries);
  for (std::size_t j = 0; j < robot::kJointCount; ++j) {
    last_.error_flags[j] |= flags::torque_off;
    if (phase_[j] == ServoPhase::running) phase_[j] = ServoPhase::off;
  }
}

void Ax12Robot::restart_switched_off() {
  for (auto& p : phase_)
    if (p == ServoPhase::off) p = ServoPhase::not_started;  // the next reads start them safely
}

}  // namespace taugait::hardware
