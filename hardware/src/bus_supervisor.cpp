#include <taugait/hardware/bus_supervisor.hpp>

#include <fmt/format.h>

#include <algorithm>

#include <taugait/hardware/serial_port.hpp>

namespace taugait::hardware {

namespace {
using us = std::chrono::microseconds;
double seconds(ServoRobot::Clock::duration d) {
  return std::chrono::duration<double>(d).count();
}
}  // namespace

BusSupervisor::BusSupervisor(ServoRobot& robot, Clock::time_point now)
    : robot_(robot),
      bus_(robot.bus()),
      c_(robot.config()),
      period_(static_cast<long long>(1e6 / robot.config().cycle_rate)),
      next_plan_(now) {}

std::vector<BusSupervisor::Event> BusSupervisor::take_events() {
  for (auto& e : robot_.take_events()) events_.push_back({true, std::move(e)});
  std::vector<Event> out;
  out.swap(events_);
  return out;
}

namespace {
double in_ms(std::chrono::microseconds d) {
  return std::chrono::duration<double, std::milli>(d).count();
}
}  // namespace

void BusSupervisor::plan_reads(Clock::time_point now) {
  if (now < next_plan_) return;
  next_plan_ = now + std::chrono::seconds(2);
  // Measured when the bus has answered; planned from the timing model before.
  const us measured = bus_.typical_transaction();
  const us goals = bus_.expected_goal_write(c_.joint_count());
  if (bus_.reads_all_at_once()) {  // one Sync Read for every servo, every cycle
    const us all = measured.count() > 0 ? measured : bus_.expected_read(c_.joint_count());
    if (!overrun_reported_ && all + goals > 0.8 * period_) {
      overrun_reported_ = true;
      events_.push_back({true, fmt::format("bus: one Sync Read of every servo takes {:.1f} ms, more than 80 % of the "
                                           "{:.0f} ms cycle: the cycles run late",
                                           in_ms(all), in_ms(period_))});
    }
    return;
  }
  const us one_read = measured.count() > 0 ? measured : bus_.expected_read(1);
  const std::size_t n = reads_per_cycle(period_, goals, one_read, c_.joint_count());
  if (n == robot_.reads_per_cycle()) return;
  robot_.set_reads_per_cycle(n);
  const double cycle_ms = in_ms(period_);
  if (n == c_.joint_count()) {
    events_.push_back({false, fmt::format("bus: a READ takes {:.1f} ms: every servo is read each {:.0f} ms cycle",
                                          in_ms(one_read), cycle_ms)});
  } else {
    const std::size_t cycles_per_reading = (c_.joint_count() + n - 1) / n;  // rounded up
    const double every = cycle_ms * static_cast<double>(cycles_per_reading);
    events_.push_back(
        {true, fmt::format("bus: a READ takes {:.1f} ms (adapter latency {:.0f} ms planned): {} of {} servos are read "
                           "per {:.0f} ms cycle, each every {:.0f} ms; goals still go out every cycle",
                           in_ms(one_read), bus_.timing().adapter_latency_ms, n, c_.joint_count(), cycle_ms, every)});
  }
}

robot::JointTargets BusSupervisor::crouch_targets(Clock::time_point now) const {
  robot::JointTargets t;
  t.position = robot::JointArray(c_.joint_count());
  const double s = c_.crouch_time > 0 ? std::clamp(seconds(now - crouch_start_) / c_.crouch_time, 0.0, 1.0) : 1.0;
  for (std::size_t j = 0; j < c_.joint_count(); ++j)
    t.position[j] = crouch_from_[j] + (c_.crouch[j] - crouch_from_[j]) * s;
  return t;
}

robot::RobotState BusSupervisor::cycle(Clock::time_point now, const robot::JointTargets& command,
                                       Clock::time_point commanded_at) {
  plan_reads(now);
  const double silence = seconds(now - commanded_at);
  if (mode_ == Mode::holding || mode_ == Mode::limp) {
    if (silence < c_.command_timeout) {
      events_.push_back({false, "commands are back"});
      if (mode_ == Mode::limp) robot_.restart_switched_off();
      mode_ = Mode::following;
    } else if (mode_ == Mode::holding && c_.limp_after > 0 && silence > c_.command_timeout + c_.limp_after) {
      events_.push_back({true, "still no command: torque off"});
      robot_.torque_off();
      mode_ = Mode::limp;
    }
  } else if (mode_ == Mode::following && silence > c_.command_timeout) {
    events_.push_back({true, fmt::format("no command for {:.2f} s: holding position", silence)});
    mode_ = Mode::holding;
  }
  if (mode_ == Mode::alarm)
    robot_.write(crouch_targets(now));
  else if (mode_ != Mode::limp)
    robot_.write(command);  // when holding, `command` is the last one: the servos stay there
  state_ = robot_.read();
  if (robot_.alarms().size() > alarms_seen_) {
    alarms_seen_ = robot_.alarms().size();
    if (mode_ != Mode::alarm) {
      mode_ = Mode::alarm;
      crouch_from_ = state_.position;
      crouch_start_ = now;
      events_.push_back({true,
                         "alarm: the other servos crouch and hold; commands are ignored until the bridge is "
                         "restarted"});
    }
  }
  if (mode_ == Mode::alarm) {
    for (std::size_t j = 0; j < c_.joint_count(); ++j)
      if (robot_.phase(j) != ServoPhase::alarm) state_.error_flags[j] |= robot::flags::safety_hold;
  }
  const auto quiet = now - robot_.last_answer();
  const auto allowed = std::max<Clock::duration>(std::chrono::milliseconds(250), 3 * period_);
  if (quiet > allowed)
    throw SerialError(fmt::format("no servo answered for {:.2f} s on {}", seconds(quiet), bus_.port().path()));
  return state_;
}

void BusSupervisor::crouch_and_stop(const robot::JointArray& from, const ServoRobot::Sleep& sleep) {
  const int steps = std::max(1, static_cast<int>(c_.crouch_time * c_.cycle_rate));
  for (int s = 1; s <= steps; ++s) {
    robot::JointTargets t;
    t.position = robot::JointArray(c_.joint_count());
    for (std::size_t j = 0; j < c_.joint_count(); ++j) t.position[j] = from[j] + (c_.crouch[j] - from[j]) * s / steps;
    robot_.write(t);
    sleep(period_);
  }
  robot_.torque_off();
}

}  // namespace taugait::hardware
