// A trial against the robot on the other side of the DDS topics, in sim::run_trial's one loop:
// two pacings of a DdsRobot.
#pragma once

#include <optional>

#include <taugait/controller/controller_core.hpp>
#include <taugait/controller/dds_robot.hpp>
#include <taugait/robot/periodic_clock.hpp>
#include <taugait/sim/trial_loop.hpp>

namespace taugait::controller {

// Lock-step with `taugait sim --clock lockstep` (a DdsRobot with Loop::lockstep): start() asks for
// a fresh settled world (command seq 0), and each command is answered before the next (read()
// waits for the state answering its seq). Reliable delivery: a command is written once (a resent
// one would step the world twice); no answer within `answer_timeout` is an error.
class LockstepRobot : public sim::TrialRobot {
 public:
  explicit LockstepRobot(DdsRobot& robot, std::chrono::milliseconds answer_timeout = std::chrono::seconds(5))
      : robot_(robot), answer_timeout_(answer_timeout) {}
  sim::TrialStatus start(robot::RobotState& state) override;
  sim::TrialStatus write(const robot::JointTargets& targets, double time, double period) override;
  sim::TrialStatus read(double time, double period, robot::RobotState& state) override;

 private:
  DdsRobot& robot_;
  std::chrono::milliseconds answer_timeout_;
  std::uint64_t awaited_ = 0;  // seq of the command last written
};

// Real time (a DdsRobot with Loop::realtime): the robot's next state is the start, then one command
// per control period on the wall clock; read() waits for the period's end and takes the newest
// state. A stall is skipped, not caught up (robot::PeriodicClock). `stop` is asked every tick:
// true ends the trial (status stopped).
class RealtimeRobot : public sim::TrialRobot {
 public:
  RealtimeRobot(DdsRobot& robot, double control_rate, bool (*stop)())
      : robot_(robot), rate_(control_rate), stop_(stop) {}
  sim::TrialStatus start(robot::RobotState& state) override;
  sim::TrialStatus write(const robot::JointTargets& targets, double time, double period) override;
  sim::TrialStatus read(double time, double period, robot::RobotState& state) override;
  std::int64_t skipped() const { return ticker_ ? ticker_->skipped() : 0; }  // control periods lost to stalls

 private:
  DdsRobot& robot_;
  double rate_;
  std::optional<robot::PeriodicClock> ticker_;  // from the start state on
  bool (*stop_)();
};

// `core`'s genome in one trial: lock-step (bit-identical to the in-process trial) or real time (a
// stall is said; the caller must not report a stopped trial's result as a score).
sim::TrialResult run_lockstep_trial(DdsRobot& robot, ControllerCore& core, const sim::TrialParams& params);
sim::TrialResult run_realtime_trial(DdsRobot& robot, ControllerCore& core, const sim::TrialParams& params,
                                    bool (*stop)());

}  // namespace taugait::controller
