// The one trial loop. Every trial runs here, whatever its pacing: in this process (a BulletRobot
// stepped per write), in lock-step with a simulator across DDS (each command answered before the
// next), or in real time (one command per period of the wall clock). The loop owns what makes a
// trial a trial (the controller tick, the actuation pipeline's averaging and latency, the command
// seq, the scorer), so every trial option behaves the same in every pacing; a TrialRobot owns only
// how a command reaches the robot and when its state comes back.
#pragma once

#include <string>

#include <taugait/robot/robot.hpp>
#include <taugait/sim/bullet_robot.hpp>
#include <taugait/sim/trial.hpp>

namespace taugait::sim {

// What a robot's call gave, after ros2_control's return_type: ok, an error (with its reason), or
// stopped (the trial is asked to end early; its result is then not a score to report).
struct TrialStatus {
  enum class Code { ok, error, stopped };
  Code code = Code::ok;
  std::string why;
  static TrialStatus ok() { return {}; }
  static TrialStatus error(std::string why) { return {Code::error, std::move(why)}; }
  static TrialStatus stopped() { return {Code::stopped, ""}; }
};

// A trial's robot and the pacing of its ticks, with explicit time after ros2_control's
// SystemInterface::read/write(time, period): `time` is the tick's trial time (s from the start),
// `period` the control period (s).
class TrialRobot {
 public:
  virtual ~TrialRobot() = default;
  // The robot at rest as the trial begins (a settled world, or the newest state of a real robot).
  virtual TrialStatus start(robot::RobotState& state) = 0;
  // The tick's targets (seq 1, 2, ... in order), applied at `time`.
  virtual TrialStatus write(const robot::JointTargets& targets, double time, double period) = 0;
  // The state at the end of the period that began at `time`.
  virtual TrialStatus read(double time, double period, robot::RobotState& state) = 0;
};

// In this process: the BulletRobot advances one control period per write. A period other than
// the robot's own is an error (it steps only its own).
class InProcessRobot : public TrialRobot {
 public:
  explicit InProcessRobot(BulletRobot& robot, double control_rate) : robot_(robot), rate_(control_rate) {}
  TrialStatus start(robot::RobotState& state) override;
  TrialStatus write(const robot::JointTargets& targets, double time, double period) override;
  TrialStatus read(double time, double period, robot::RobotState& state) override;

 private:
  BulletRobot& robot_;
  double rate_;
};

// Runs one trial of `controller` on `robot`: each tick the controller's output goes through the
// trial's Actuation (command averaging, latency), is written with seq = tick + 1 and scored with
// the state read back (TrialScorer). A status `error` throws std::runtime_error with its reason;
// `stopped` ends the trial where it is.
TrialResult run_trial(TrialRobot& robot, const TrialParams& params, const Controller& controller);

}  // namespace taugait::sim
