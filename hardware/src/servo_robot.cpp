#include <taugait/hardware/servo_robot.hpp>

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <span>

#include <taugait/hardware/ax12_servo_bus.hpp>
#include <taugait/hardware/x_servo_bus.hpp>

namespace taugait::hardware {

namespace flags = robot::flags;

namespace {
constexpr double kDegPerRad = 180.0 / 3.14159265358979323846;
}  // namespace

ServoRobot::ServoRobot(std::unique_ptr<ServoBus> bus, HardwareConfig config, Now now)
    : bus_(std::move(bus)), c_(std::move(config)), now_(std::move(now)) {
  if (bus_->protocol() != c_.protocol())
    throw std::invalid_argument(fmt::format("the config's servos are {} (Protocol {}), the bus speaks Protocol {}",
                                            c_.joints[0].model->name, int(c_.protocol()), int(bus_->protocol())));
  const std::size_t n = c_.joint_count();
  phase_.assign(n, ServoPhase::not_started);
  present_units_.assign(n, 0);
  eeprom_.assign(n, ServoProbe{});
  clamped_.assign(n, false);
  ramp_until_.assign(n, {});
  last_answer_.assign(n, {});
  last_recovery_.assign(n, {});
  overloads_.assign(n, {});
  reads_per_cycle_ = n;
  last_ = robot::sized_state(n);
  last_.error_flags.fill(flags::not_started | flags::no_response);
}

ServoRobot::ServoRobot(Ax12Bus& bus, HardwareConfig config, Now now)
    : ServoRobot(std::make_unique<Ax12ServoBus>(bus), std::move(config), std::move(now)) {}

ServoRobot::ServoRobot(Protocol2Bus& bus, const HardwareConfig& config, Now now)
    : ServoRobot(std::make_unique<XServoBus>(bus, config), config, std::move(now)) {}

int ServoRobot::units_of(std::size_t j, double rad) const {
  return bus_->count_of(j, c_.joints[j].direction * (rad - c_.joints[j].offset));
}
double ServoRobot::rad_of(std::size_t j, int u) const {
  return c_.joints[j].direction * bus_->rad_of(j, u) + c_.joints[j].offset;
}
std::string ServoRobot::name(std::size_t j) const {
  return fmt::format("joint {} ({}, servo {})", j, c_.joint_name(j), int(c_.joints[j].id));
}
std::pair<int, int> ServoRobot::limit_units(std::size_t j) const {
  const int a1 = units_of(j, -c_.limit(j)), a2 = units_of(j, c_.limit(j));
  return {std::min(a1, a2), std::max(a1, a2)};
}

std::vector<std::string> ServoRobot::take_events() {
  std::vector<std::string> e;
  e.swap(events_);
  return e;
}

void ServoRobot::set_reads_per_cycle(std::size_t n) {
  reads_per_cycle_ = std::clamp<std::size_t>(n, 1, c_.joint_count());
}

bool ServoRobot::probe(std::size_t j) {
  const auto p = bus_->probe(c_.joints[j].id);
  if (!p) return false;
  present_units_[j] = p->position;
  eeprom_[j] = *p;
  last_.position[j] = rad_of(j, p->position);
  last_.voltage[j] = p->voltage;
  last_.temperature[j] = p->temperature;
  last_answer_[j] = now_();
  return true;
}

bool ServoRobot::bring_up(std::size_t j, std::vector<std::string>& notes) {
  const auto id = c_.joints[j].id;
  const auto [lo, hi] = limit_units(j);
  // EEPROM: compare what probe() read, write only what differs (its write cycles are limited).
  const ServoProbe& e = eeprom_[j];
  const auto written = bus_->settle_eeprom(id, e, lo, hi);
  if (!written) return false;
  if (*written > 0) {
    eeprom_bytes_ += *written;
    if (e.return_delay != 0) notes.push_back(fmt::format("{}: return delay {} us -> 0", name(j), 2 * e.return_delay));
    if (e.min_limit != lo || e.max_limit != hi)
      notes.push_back(
          fmt::format("{}: angle limits {}..{} -> {}..{} units", name(j), e.min_limit, e.max_limit, lo, hi));
    if (e.operating_mode >= 0 && e.operating_mode != 3)
      notes.push_back(fmt::format("{}: operating mode {} -> 3 (position control)", name(j), e.operating_mode));
    eeprom_[j].return_delay = 0;
    eeprom_[j].min_limit = lo;
    eeprom_[j].max_limit = hi;
    if (eeprom_[j].operating_mode >= 0) eeprom_[j].operating_mode = 3;
  }
  // RAM (no wear): the goal where the servo is (or the nearest limit, approached at the ramp
  // speed), the speed cap and the drive settings. Only then torque on.
  const int here = present_units_[j];
  const int goal = std::clamp(here, lo, hi);
  if (goal != here)
    notes.push_back(
        fmt::format("{} is at {:.1f} deg, outside its limits of +-{:.1f} deg: it goes to the limit at {} rad/s",
                    name(j), rad_of(j, here) * kDegPerRad, c_.limit(j) * kDegPerRad, c_.ramp_speed));
  if (!bus_->hold_and_enable(id, goal, c_.ramp_speed, c_)) return false;
  phase_[j] = ServoPhase::running;
  last_answer_[j] = now_();
  // The ramp covers at least the way back from outside the limits.
  const double way = std::fabs(rad_of(j, goal) - rad_of(j, here)) / c_.ramp_speed;
  ramp_until_[j] =
      now_() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(std::max(c_.ramp_time, way)));
  last_.error_flags[j] = 0;
  return true;
}

StartReport ServoRobot::start(const Sleep& sleep) {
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
    for (std::size_t j = 0; j < c_.joint_count(); ++j)
      if (phase_[j] == ServoPhase::not_started && probe(j)) progress |= bring_up(j, r.notes);
    const bool all = std::all_of(phase_.begin(), phase_.end(), [](ServoPhase p) { return p == ServoPhase::running; });
    if (all || (!progress && now_() >= deadline)) break;
    if (!progress) sleep(std::chrono::milliseconds(20));
  }
  for (std::size_t j = 0; j < c_.joint_count(); ++j) {
    if (phase_[j] == ServoPhase::running) continue;
    r.missing.push_back(j);
    last_.error_flags[j] = flags::not_started | flags::no_response;
  }
  r.eeprom_bytes = eeprom_bytes_ - eeprom_before;
  r.took = std::chrono::duration_cast<std::chrono::microseconds>(now_() - t0);
  return r;
}

void ServoRobot::write(const robot::JointTargets& t) {
  std::vector<ServoGoal> goals;
  const auto now = now_();
  if (t.position.size() != c_.joint_count() || (t.speed && t.speed->size() != c_.joint_count()))
    throw std::invalid_argument(
        fmt::format("targets for {} joints; the robot has {}", t.position.size(), c_.joint_count()));
  for (std::size_t j = 0; j < c_.joint_count(); ++j) {
    if (phase_[j] != ServoPhase::running) continue;  // no goal for a servo we have not started
    const double goal = std::clamp(t.position[j], -c_.limit(j), c_.limit(j));
    clamped_[j] = goal != t.position[j];
    // 0 = full speed; a commanded 0 rad/s is the slowest the servo goes, not full speed.
    double speed = t.speed ? std::max(std::fabs((*t.speed)[j]), 1e-9) : 0;
    if (now < ramp_until_[j]) speed = speed == 0 ? c_.ramp_speed : std::min(speed, c_.ramp_speed);
    goals.push_back({c_.joints[j].id, units_of(j, goal), speed});
  }
  bus_->write_goals(goals);
  last_.command_seq = t.seq;
}

ServoRobot::Clock::time_point ServoRobot::last_answer() const {
  return *std::max_element(last_answer_.begin(), last_answer_.end());
}

std::uint16_t ServoRobot::alarm_flag(std::size_t j) const {
  std::uint16_t f = 0;
  for (const auto& a : alarms_)
    if (a.joint == j) f |= a.flag;
  return f;
}

void ServoRobot::raise_alarm(std::size_t j, std::uint16_t flag, std::string why) {
  bus_->torque_off(c_.joints[j].id);  // best effort: the servo may be the problem
  phase_[j] = ServoPhase::alarm;
  events_.push_back(fmt::format("alarm: {} {}: torque off", name(j), why));
  alarms_.push_back({j, flag, std::move(why)});
}

void ServoRobot::take_sample(std::size_t j, const std::optional<ServoSample>& data) {
  const auto now = now_();
  const std::uint16_t clamped = clamped_[j] ? flags::command_clamped : 0;
  if (!data) {
    last_.error_flags[j] =
        static_cast<std::uint16_t>((last_.error_flags[j] & ~flags::command_clamped) | clamped | flags::no_response);
    // Silent for rejoin_after, or for three of its own readings when a slow bus reads it rarely.
    const double cycles_per_reading = std::ceil(double(c_.joint_count()) / double(reads_per_cycle_));
    const double allowed = std::max(c_.rejoin_after, 3 * cycles_per_reading / c_.cycle_rate);
    if (phase_[j] == ServoPhase::running && now - last_answer_[j] > std::chrono::duration<double>(allowed)) {
      phase_[j] = ServoPhase::not_started;  // its position is unknown now: start it again when it answers
      events_.push_back(fmt::format("{} has not answered for {:.2f} s: no goals until it answers and is restarted",
                                    name(j), std::chrono::duration<double>(now - last_answer_[j]).count()));
    }
    return;
  }
  last_answer_[j] = now;
  const ServoSample& d = *data;
  present_units_[j] = d.position;
  last_.position[j] = rad_of(j, d.position);
  last_.velocity[j] = c_.joints[j].direction * d.velocity;
  last_.load[j] = c_.joints[j].direction * d.load;
  last_.voltage[j] = d.voltage;
  last_.temperature[j] = d.temperature;
  const bool overheating = d.error & flags::overheat, input_voltage = d.error & flags::voltage,
             overload = d.error & flags::overload;
  std::uint16_t f = static_cast<std::uint16_t>(clamped | d.error);
  if (phase_[j] == ServoPhase::off) f |= flags::torque_off;
  if (phase_[j] == ServoPhase::alarm) {
    last_.error_flags[j] = static_cast<std::uint16_t>(f | flags::torque_off | alarm_flag(j));
    return;
  }
  if (d.temperature > c_.max_temperature || overheating)
    raise_alarm(j, flags::overheat,
                fmt::format("at {} deg C (limit {} deg C{})", d.temperature, c_.max_temperature,
                            overheating ? ", the servo's own overheat alarm" : ""));
  else if (last_.voltage[j] < c_.min_voltage || last_.voltage[j] > c_.max_voltage || input_voltage)
    raise_alarm(
        j, flags::voltage,
        fmt::format("supply {:.1f} V (allowed {:.1f}..{:.1f} V)", last_.voltage[j], c_.min_voltage, c_.max_voltage));
  else if (overload && now - last_recovery_[j] > std::chrono::seconds(1)) {
    auto& times = overloads_[j];
    times.push_back(now);
    while (!times.empty() && now - times.front() > std::chrono::duration<double>(c_.overload_alarm_window))
      times.pop_front();
    if (static_cast<int>(times.size()) >= c_.overload_alarm_count) {
      raise_alarm(j, flags::overload,
                  fmt::format("overloaded {} times within {} s", times.size(), c_.overload_alarm_window));
    } else {
      last_recovery_[j] = now;
      const Recovery r = bus_->recover_overload(c_.joints[j].id, c_);
      if (r != Recovery::failed) ++recoveries_;
      if (r == Recovery::restart) {  // rebooted: started again like a new servo on the next reads
        phase_[j] = ServoPhase::not_started;
        events_.push_back(fmt::format("{} overloaded: rebooted, it is started again", name(j)));
      }
    }
  }
  if (phase_[j] == ServoPhase::alarm) f |= static_cast<std::uint16_t>(flags::torque_off | alarm_flag(j));
  last_.error_flags[j] = f;
}

robot::RobotState ServoRobot::read() {
  // This cycle's servos, round-robin; the running ones are read in one go (one transaction on
  // Protocol 2.0), the others probed and started when they answer.
  std::vector<std::size_t> running, waiting;
  for (std::size_t k = 0; k < reads_per_cycle_; ++k) {
    const std::size_t j = next_read_;
    next_read_ = (next_read_ + 1) % c_.joint_count();
    (phase_[j] != ServoPhase::not_started ? running : waiting).push_back(j);
  }
  std::vector<std::uint8_t> ids;
  ids.reserve(running.size());
  for (auto j : running) ids.push_back(c_.joints[j].id);
  const auto samples = ids.empty() ? std::vector<std::optional<ServoSample>>{} : bus_->read(ids);
  for (std::size_t k = 0; k < running.size(); ++k) take_sample(running[k], samples[k]);
  for (auto j : waiting) {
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

void ServoRobot::torque_off() {
  std::vector<std::uint8_t> ids;
  for (const auto& j : c_.joints) ids.push_back(j.id);
  bus_->torque_off_all(ids);
  for (std::size_t j = 0; j < c_.joint_count(); ++j) {
    last_.error_flags[j] |= flags::torque_off;
    if (phase_[j] == ServoPhase::running) phase_[j] = ServoPhase::off;
  }
}

void ServoRobot::restart_switched_off() {
  for (auto& p : phase_)
    if (p == ServoPhase::off) p = ServoPhase::not_started;  // the next reads start them safely
}

}  // namespace taugait::hardware
