// sim::run_trial's one loop, on a fake robot of the test's own (no physics, no DDS): what every
// pacing gets from it (seq, time, period, the actuation's latency and averaging), and what a
// robot's status does to the trial (an error names itself, stopped ends it where it is).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <taugait/sim/trial_loop.hpp>

using namespace taugait;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

namespace {

// Records every call; its state's joint 0 is the last position written, its base moves 1 mm per
// command. `fail_at` / `stop_at`: the read of that seq returns error / stopped.
struct FakeRobot : sim::TrialRobot {
  std::vector<robot::JointTargets> written;
  std::vector<double> times, periods;
  std::uint64_t fail_at = 0, stop_at = 0;
  robot::RobotState state = robot::sized_state(robot::kQuadratotJoints);

  FakeRobot() { state.base = robot::BasePose{}; }
  sim::TrialStatus start(robot::RobotState& s) override {
    s = state;
    return sim::TrialStatus::ok();
  }
  sim::TrialStatus write(const robot::JointTargets& t, double time, double period) override {
    written.push_back(t);
    times.push_back(time);
    periods.push_back(period);
    return sim::TrialStatus::ok();
  }
  sim::TrialStatus read(double time, double period, robot::RobotState& s) override {
    const std::uint64_t seq = written.back().seq;
    if (seq == fail_at) return sim::TrialStatus::error("servo 3 did not answer");
    if (seq == stop_at) return sim::TrialStatus::stopped();
    state.time = time + period;
    state.command_seq = seq;
    state.position = written.back().position;
    state.base->position[0] += 0.001;
    s = state;
    return sim::TrialStatus::ok();
  }
};

sim::TrialParams params() {
  sim::TrialParams p;
  p.duration = 0.1;  // 16 ticks at 160 Hz
  p.control_rate = 160;
  return p;
}

// The controller's output at tick k (from 1) is k on every joint.
sim::Controller counting() {
  auto k = std::make_shared<double>(0);
  return [k](const robot::RobotState&) {
    robot::JointArray q(robot::kQuadratotJoints);
    q.fill(++*k);
    return q;
  };
}

}  // namespace

TEST(TrialLoop, EveryTickIsWrittenInOrderWithItsTrialTimeAndPeriod) {
  FakeRobot robot;
  const sim::TrialResult r = sim::run_trial(robot, params(), counting());
  ASSERT_EQ(robot.written.size(), 16u);
  for (std::size_t i = 0; i < 16; ++i) {
    EXPECT_EQ(robot.written[i].seq, i + 1);
    EXPECT_EQ(robot.times[i], static_cast<double>(i) / 160);
    EXPECT_EQ(robot.periods[i], 1.0 / 160);
    EXPECT_EQ(robot.written[i].position[0], static_cast<double>(i + 1));
  }
  EXPECT_NEAR(r.distance, 0.016, 1e-12);
}

// The pipeline is the loop's, so a lock-step or real-time trial gets it as the in-process one does.
TEST(TrialLoop, LatencyAndAveragingAreAppliedByTheLoopForEveryRobot) {
  sim::TrialParams p = params();
  p.command_latency_ticks = 2;
  FakeRobot late;
  sim::run_trial(late, p, counting());
  EXPECT_EQ(late.written[0].position[0], 0.0) << "in flight: the settled zero pose";
  EXPECT_EQ(late.written[1].position[0], 0.0);
  EXPECT_EQ(late.written[2].position[0], 1.0);
  EXPECT_EQ(late.written[15].position[0], 14.0);
  p.command_latency_ticks = 0;
  p.command_averaging = 4;
  FakeRobot averaged;
  sim::run_trial(averaged, p, counting());
  // The zero pose until the first mean (of ticks 1..4), held for 4 ticks, then the next (5..8).
  for (std::size_t i = 0; i < 3; ++i) EXPECT_EQ(averaged.written[i].position[0], 0.0) << i;
  for (std::size_t i = 3; i < 7; ++i) EXPECT_EQ(averaged.written[i].position[0], 2.5) << i;
  EXPECT_EQ(averaged.written[7].position[0], 6.5);
}

TEST(TrialLoop, ARobotsErrorStopsTheTrialNamingItAndStoppedEndsItWhereItIs) {
  FakeRobot failing;
  failing.fail_at = 5;
  EXPECT_THAT([&] { sim::run_trial(failing, params(), counting()); },
              ThrowsMessage<std::runtime_error>(HasSubstr("servo 3 did not answer")));
  EXPECT_EQ(failing.written.size(), 5u);
  FakeRobot stopped;
  stopped.stop_at = 7;
  const sim::TrialResult r = sim::run_trial(stopped, params(), counting());
  EXPECT_EQ(stopped.written.size(), 7u);
  EXPECT_NEAR(r.distance, 0.006, 1e-12) << "scored up to the last state read";
}

TEST(TrialLoop, TheSimulatedRobotRefusesAPeriodOtherThanItsOwn) {
  const sim::SimSetup setup = sim::load_sim_setup(std::string(TAUGAIT_SOURCE_DIR) + "/configs");
  const auto bullet = sim::settled_robot(setup);
  sim::InProcessRobot in_process(*bullet, setup.trial.control_rate);
  sim::TrialParams p = setup.trial;
  p.control_rate = 100;
  p.duration = 0.05;
  EXPECT_THAT([&] { sim::run_trial(in_process, p, counting()); },
              ThrowsMessage<std::runtime_error>(HasSubstr("the simulated robot steps 1/160 s per command")));
}
