// What the motors get for each controller tick under a trial's actuation settings: the mean of
// `command_averaging` ticks, held as long (CommandAverager), arriving `command_latency_ticks`
// ticks late (until then, the zero pose the robot settled in). One pipeline for every trial
// loop, so a trial in process, one in lock-step over DDS and a real-time controller command the
// motors alike.
#pragma once

#include <deque>

#include <taugait/robot/robot.hpp>
#include <taugait/sim/command_averager.hpp>
#include <taugait/sim/sim_config.hpp>

namespace taugait::sim {

class Actuation {
 public:
  explicit Actuation(const TrialParams& p)
      : average_(p.command_averaging),
        latency_(static_cast<std::size_t>(p.command_latency_ticks < 0 ? 0 : p.command_latency_ticks)) {}
  // One controller tick in; the command the motors get this tick out.
  robot::JointArray push(const robot::JointArray& tick) {
    robot::JointArray now = average_.push(tick);
    if (latency_ == 0) return now;
    if (in_flight_.empty()) in_flight_.assign(latency_, robot::JointArray(tick.size()));  // the zero pose
    in_flight_.push_back(now);
    now = in_flight_.front();
    in_flight_.pop_front();
    return now;
  }

 private:
  CommandAverager average_;
  std::size_t latency_;
  std::deque<robot::JointArray> in_flight_;
};

}  // namespace taugait::sim
