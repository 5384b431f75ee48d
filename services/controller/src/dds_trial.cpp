#include <taugait/controller/dds_trial.hpp>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <string>

namespace taugait::controller {

namespace {
// A timeout's message, plus why the robot's states were refused when they were (another robot's
// joint count answers every command, yet never counts as an answer).
std::string unanswered(const DdsRobot& robot, std::string what) {
  if (robot.refused_states() > 0)
    what += fmt::format(" ({} of its joint states refused: {})", robot.refused_states(), robot.last_refusal());
  if (!robot.robot_mismatch().empty())
    what += "; the robot on the joint topics is not this one: " + robot.robot_mismatch();
  return what;
}
}  // namespace

sim::TrialStatus LockstepRobot::start(robot::RobotState& state) {
  // The reset is sent again until answered: our reader may have matched the simulator's writer
  // before that writer matched our reader, and a reply written in between never reaches us. A
  // repeated reset is harmless (the same settled world; its extra reply answers seq 0, not 1).
  const robot::JointTargets reset = robot::zero_targets(robot_.joint_count(), 0);
  for (int attempt = 0; attempt < 20; ++attempt) {
    robot_.write(reset);
    if (const auto s = robot_.wait_for(0, std::chrono::milliseconds(500))) {
      state = *s;
      return sim::TrialStatus::ok();
    }
  }
  return sim::TrialStatus::error(unanswered(robot_, "the lock-step simulator sent no settled state within 10 s"));
}

sim::TrialStatus LockstepRobot::write(const robot::JointTargets& targets, double, double) {
  robot_.write(targets);
  awaited_ = targets.seq;
  return sim::TrialStatus::ok();
}

sim::TrialStatus LockstepRobot::read(double, double, robot::RobotState& state) {
  const std::optional<robot::RobotState> s = robot_.wait_for(awaited_, answer_timeout_);
  if (!s)
    return sim::TrialStatus::error(
        unanswered(robot_, fmt::format("the lock-step simulator did not answer command {} within {} s", awaited_,
                                       static_cast<double>(answer_timeout_.count()) / 1000)));
  state = *s;
  return sim::TrialStatus::ok();
}

sim::TrialStatus RealtimeRobot::start(robot::RobotState& state) {
  const std::optional<robot::RobotState> s = robot_.wait_for(0, std::chrono::seconds(10));
  if (!s) return sim::TrialStatus::error(unanswered(robot_, "the simulator sent no state"));
  state = *s;
  ticker_.emplace(rate_);
  return sim::TrialStatus::ok();
}

sim::TrialStatus RealtimeRobot::write(const robot::JointTargets& targets, double, double) {
  robot_.write(targets);
  return sim::TrialStatus::ok();
}

sim::TrialStatus RealtimeRobot::read(double, double, robot::RobotState& state) {
  ticker_->sleep();
  if (stop_()) return sim::TrialStatus::stopped();
  state = robot_.read();
  return sim::TrialStatus::ok();
}

namespace {
// The genome's controller as the loop ticks it (its actuation is the loop's).
sim::Controller of(ControllerCore& core) {
  return [&core](const robot::RobotState&) { return core.step(); };
}
}  // namespace

sim::TrialResult run_lockstep_trial(DdsRobot& robot, ControllerCore& core, const sim::TrialParams& params) {
  LockstepRobot lockstep(robot);
  return sim::run_trial(lockstep, params, of(core));
}

sim::TrialResult run_realtime_trial(DdsRobot& robot, ControllerCore& core, const sim::TrialParams& params,
                                    bool (*stop)()) {
  RealtimeRobot realtime(robot, params.control_rate, stop);
  sim::TrialResult r = sim::run_trial(realtime, params, of(core));
  if (realtime.skipped())
    spdlog::warn(
        "the controller fell behind real time: {} control periods skipped; a stalled real-time trial is not the "
        "trial the simulator scores in lock-step",
        realtime.skipped());
  return r;
}

}  // namespace taugait::controller
