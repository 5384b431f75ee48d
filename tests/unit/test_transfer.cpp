// The sim-to-real comparison's arithmetic on hand-made signals, and the signals file it reads.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <taugait/errors/errors.hpp>
#include <taugait/evolution/errors.hpp>
#include <taugait/experiment/transfer_study.hpp>

using namespace taugait::experiment;

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;
namespace {
JointSignals constant(std::size_t ticks, double command, double position, double dt = 1.0 / 160) {
  JointSignals s;
  for (std::size_t k = 0; k < ticks; ++k) {
    s.time.push_back(static_cast<double>(k) * dt);
    taugait::robot::JointArray c(taugait::robot::kQuadratotJoints), p(taugait::robot::kQuadratotJoints);
    c.fill(command);
    p.fill(position);
    s.command.push_back(c);
    s.position.push_back(p);
  }
  s.joint_names = taugait::robot::quadratot_joint_names();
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
    for (const char* n : taugait::robot::kQuadratotJointNames) f << ",command_" << n;
    for (const char* n : taugait::robot::kQuadratotJointNames) f << ",position_" << n;
    f << ",base_x,base_y,base_z\n";
    for (int k = 0; k < 3; ++k) {
      f << k * 0.00625;
      for (int i = 0; i < 9; ++i) f << "," << 0.1 * i;
      for (int i = 0; i < 9; ++i) f << "," << -0.1 * i;
      f << ",0,0,0\n";
    }
  }
  const JointSignals s = read_signals_csv(path, taugait::robot::quadratot_joint_names());
  ASSERT_EQ(s.time.size(), 3u);
  EXPECT_DOUBLE_EQ(s.time[2], 0.0125);
  EXPECT_DOUBLE_EQ(s.command[1][4], 0.4);
  EXPECT_DOUBLE_EQ(s.position[1][4], -0.4);
  std::ofstream(path, std::ios::app) << "0.01875,1,2\n";
  EXPECT_THAT([&] { read_signals_csv(path, taugait::robot::quadratot_joint_names()); },
              ThrowsMessage<taugait::evolution::InvalidInput>(
                  HasSubstr(path + ":5: 3 cells, the header has 22: no value for 'position_upper_left_hip'")));
}

// The study-level core with a fake rig: which runs it replays, in which order, what it compares,
// when it stops, and the files it writes.
namespace {

struct FakeRig : TransferRig {
  std::vector<std::string> calls;
  TransferReplay in_simulator(const StudyRun& run) override {
    calls.push_back("sim " + run.id());
    return {score(run.index, 2.0), constant(200, 0.25, 0.25)};
  }
  TransferReplay through_bridge(const StudyRun& run) override {
    calls.push_back("bridge " + run.id());
    return {score(0, 1.5), constant(150, 0.25, 0.125)};  // lags by 0.125 rad, and is shorter
  }
  static taugait::gait::Score score(double f, double fm) {
    taugait::gait::Score s;
    s.fitness = f, s.fitness_distance = f + 1, s.fitness_frequency = fm;
    return s;
  }
};

// A study directory whose runs `with_champion` hold a champion file (the fake rig reads nothing).
std::filesystem::path study(const std::string& name, const std::vector<std::string>& with_champion, StudyPlan& plan) {
  auto dir = std::filesystem::path(::testing::TempDir()) / name;
  std::filesystem::remove_all(dir);
  plan.methods = {"hyperneat", "tau-hyperneat"};
  plan.runs = 2;
  for (const auto& id : with_champion) {
    std::filesystem::create_directories(dir / id);
    std::ofstream(dir / id / "champion.genome.yaml") << "placeholder\n";
  }
  return dir;
}

}  // namespace

TEST(TransferStudy, ReplaysEachChampionInTheSimulatorThenThroughTheBridgeAndCompares) {
  StudyPlan plan;
  const auto dir = study("transfer_core", {"tau-hyperneat-2", "hyperneat-1"}, plan);
  FakeRig rig;
  std::ostringstream progress;
  const TransferOutcome done = run_transfer(plan, dir, rig, {}, nullptr, progress);
  EXPECT_EQ(rig.calls, (std::vector<std::string>{"sim hyperneat-1", "bridge hyperneat-1", "sim tau-hyperneat-2",
                                                 "bridge tau-hyperneat-2"}));
  ASSERT_EQ(done.rows.size(), 2u);
  EXPECT_FALSE(done.interrupted);
  const TransferRow& r = done.rows[1];
  EXPECT_EQ(r.run, "tau-hyperneat-2");
  EXPECT_EQ(r.sim_f, 2);
  EXPECT_EQ(r.sim_fd, 3);
  EXPECT_EQ(r.sim_fm, 2.0);
  EXPECT_EQ(r.servo_fm, 1.5);
  EXPECT_EQ(r.comparison.ticks, 150u);  // up to the shorter
  EXPECT_DOUBLE_EQ(r.comparison.position_rms, 0.125);
  EXPECT_DOUBLE_EQ(r.comparison.command_rms, 0);
  EXPECT_DOUBLE_EQ(r.comparison.servo_tracking_rms, 0.125);
  EXPECT_NE(progress.str().find("transfer: tau-hyperneat-2 in the simulator, through the bridge: F_m 2.00 / 1.50"),
            std::string::npos)
      << progress.str();

  write_transfer_files(dir / "out", "transfer_core", done.rows, {{}, 4, "the/study"});
  std::ifstream csv(dir / "out" / "transfer.csv");
  std::string header, row;
  std::getline(csv, header);
  EXPECT_EQ(std::count(header.begin(), header.end(), ','), 18) << header;  // 10 columns + 9 joints
  std::getline(csv, row);
  EXPECT_EQ(row.rfind("hyperneat-1,1,2,2,1.5,150,0.125,0,0,0.125,0.125,", 0), 0u) << row;
  std::ifstream md_in(dir / "out" / "transfer.md");
  const std::string md((std::istreambuf_iterator<char>(md_in)), {});
  EXPECT_NE(md.find("`taugait experiment transfer the/study --latency-ms 4`"), std::string::npos) << md;
  EXPECT_NE(md.find("| tau-hyperneat-2 | 2.000 | 3.000 | 2.000 | 1.500 | 0.125 | 0.000 | 0.000 | 0.125 |"),
            std::string::npos)
      << md;
}

TEST(TransferStudy, OnlyTheRunsAskedForAndItStopsWhenAsked) {
  StudyPlan plan;
  const auto dir = study("transfer_select", {"hyperneat-1", "hyperneat-2", "tau-hyperneat-1"}, plan);
  FakeRig rig;
  std::ostringstream progress;
  TransferSettings only;
  only.runs = {"tau-hyperneat-1"};
  EXPECT_EQ(run_transfer(plan, dir, rig, only, nullptr, progress).rows.size(), 1u);
  EXPECT_EQ(rig.calls, (std::vector<std::string>{"sim tau-hyperneat-1", "bridge tau-hyperneat-1"}));

  FakeRig stopped;
  int asked = 0;
  const TransferOutcome done = run_transfer(
      plan, dir, stopped, {}, [&] { return ++asked == 2; }, progress);
  EXPECT_TRUE(done.interrupted);
  EXPECT_EQ(done.rows.size(), 1u) << "the run finished before the stop is kept";
  EXPECT_EQ(stopped.calls.size(), 2u);
}

TEST(TransferStudy, AStudyWithoutAChampionIsNamed) {
  StudyPlan plan;
  const auto dir = study("transfer_none", {}, plan);
  FakeRig rig;
  std::ostringstream progress;
  EXPECT_THAT([&] { run_transfer(plan, dir, rig, {}, nullptr, progress); },
              ThrowsMessage<taugait::BadInput>(HasSubstr("has no champion.genome.yaml in its runs")));
  EXPECT_TRUE(rig.calls.empty());
}
