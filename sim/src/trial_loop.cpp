#include <taugait/sim/trial_loop.hpp>

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include <taugait/sim/actuation.hpp>

namespace taugait::sim {

TrialStatus InProcessRobot::start(robot::RobotState& state) {
  state = robot_.read();
  return TrialStatus::ok();
}

TrialStatus InProcessRobot::write(const robot::JointTargets& targets, double, double period) {
  if (std::abs(period * rate_ - 1) > 1e-9)
    return TrialStatus::error(
        fmt::format("the simulated robot steps 1/{} s per command; the trial asked for {} s", rate_, period));
  robot_.write(targets);
  return TrialStatus::ok();
}

TrialStatus InProcessRobot::read(double, double, robot::RobotState& state) {
  state = robot_.read();
  return TrialStatus::ok();
}

TrialResult run_trial(TrialRobot& robot, const TrialParams& p, const Controller& controller) {
  robot::RobotState state;
  if (TrialStatus s = robot.start(state); s.code != TrialStatus::Code::ok)
    throw std::runtime_error(s.code == TrialStatus::Code::stopped ? "the trial was stopped before it began" : s.why);
  TrialScorer scorer(p, state);
  const auto ticks = static_cast<long>(std::lround(p.duration * p.control_rate));
  const double period = 1.0 / p.control_rate;
  Actuation actuation(p);
  robot::JointTargets targets;
  for (long t = 0; t < ticks; ++t) {
    const double time = static_cast<double>(t) / p.control_rate;
    targets.position = actuation.push(controller(state));
    targets.seq = static_cast<std::uint64_t>(t + 1);
    TrialStatus s = robot.write(targets, time, period);
    if (s.code == TrialStatus::Code::ok) s = robot.read(time, period, state);
    if (s.code == TrialStatus::Code::stopped) break;
    if (s.code == TrialStatus::Code::error) throw std::runtime_error(s.why);
    if (!scorer.tick(targets.position, state)) break;
  }
  return scorer.finish();
}

}  // namespace taugait::sim
