// The sim-to-real comparison's arithmetic on hand-made signals, and the signals file it reads.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include <taugait/evolution/errors.hpp>
#include <taugait/experiment/transfer.hpp>

using namespace taugait::experiment;

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;
namespace {
JointSignals constant(std::size_t ticks, double command, double position, double dt = 1.0 / 160) {
  JointSignals s;
  for (std::size_t k = 0; k < ticks; ++k) {
    s.time.push_back(static_cast<double>(k) * dt);
    taugait::robot::JointArray c{}, p{};
    c.fill(command);
    p.fill(position);
    s.command.push_back(c);
    s.position.push_back(p);
  }
  return s;
}
}  // namespace

TEST(Transfer, RmsDifferencesByHand) {
  const JointSignals sim = constant(10, 0.5, 0.4);  // tracking error 0.1 everywhere
  JointSignals servo = constant(12, 0.5, 0.2);      // 0.3; two more ticks than sim
  servo.position[3][0] = 0.4 + 0.6;                 // one joint, one tick: 0.6 away from sim
  const TransferComparison c = compare_signals(sim, servo, 0.0);
  EXPECT_EQ(c.ticks, 10u);
  EXPECT_NEAR(c.command_rms, 0.0, 1e-15);
  EXPECT_NEAR(c.sim_tracking_rms, 0.1, 1e-12);
  // Joint 0: nine ticks 0.2 away, one 0.6 away. The others: 0.2 throughout.
  EXPECT_NEAR(c.position_rms_joint[0], std::sqrt((9 * 0.04 + 0.36) / 10), 1e-12);
  EXPECT_NEAR(c.position_rms_joint[5], 0.2, 1e-12);
  EXPECT_NEAR(c.position_rms, std::sqrt((90 * 0.04 - 0.04 + 0.36) / 90), 1e-12);
  EXPECT_NEAR(c.servo_tracking_rms, std::sqrt((89 * 0.09 + 0.25) / 90), 1e-12);
  // From 5 ticks on: ticks 5..9.
  EXPECT_EQ(compare_signals(sim, servo, 5.0 / 160).ticks, 5u);
  EXPECT_THROW(compare_signals(sim, servo, 1.0), taugait::evolution::InvalidInput);
}

TEST(Transfer, TheSignalsFileIsReadAndABadOneNamed) {
  const std::string path = ::testing::TempDir() + "/signals.csv";
  {
    std::ofstream f(path);
    f << "time";
    // A file from before the base quaternion was recorded: it still reads.
    for (const char* n : taugait::robot::kJointNames) f << ",command_" << n;
    for (const char* n : taugait::robot::kJointNames) f << ",position_" << n;
    f << ",base_x,base_y,base_z\n";
    for (int k = 0; k < 3; ++k) {
      f << k * 0.00625;
      for (int i = 0; i < 9; ++i) f << "," << 0.1 * i;
      for (int i = 0; i < 9; ++i) f << "," << -0.1 * i;
      f << ",0,0,0\n";
    }
  }
  const JointSignals s = read_signals_csv(path);
  ASSERT_EQ(s.time.size(), 3u);
  EXPECT_DOUBLE_EQ(s.time[2], 0.0125);
  EXPECT_DOUBLE_EQ(s.command[1][4], 0.4);
  EXPECT_DOUBLE_EQ(s.position[1][4], -0.4);
  std::ofstream(path, std::ios::app) << "0.01875,1,2\n";
  EXPECT_THAT([&] { read_signals_csv(path); },
              ThrowsMessage<taugait::evolution::InvalidInput>(
                  HasSubstr(path + ":5: 3 cells, the header has 22: no value for 'position_upper_left_hip'")));
}
