// taugait and another vendor's DDS on one host, both with their defaults: Eclipse Cyclone DDS
// 0.10 (types from its own idlc) reads what `taugait sim` publishes, and taugait's tools read what
// Cyclone writes. Values are compared bit for bit, sample by sample (matched by seq).
#include <gtest/gtest.h>

#include <yaml-cpp/yaml.h>

#include <csignal>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>

#include "json_compare.hpp"
#include "process.hpp"

using taugait::test::json_lines;
using taugait::test::Process;
using taugait::test::taugait_bin;
using namespace std::chrono_literals;

namespace {

Process cyclone(std::vector<std::string> args, std::vector<std::string> env = {}) {
  args.insert(args.begin(), CYCLONE_PEER);
  return Process(args, env);
}

Process run_taugait(std::vector<std::string> args, std::vector<std::string> env = {}) {
  args.insert(args.begin(), taugait_bin());
  return Process(args, env);
}

// seq -> the sample's line, for the samples of `out`.
std::map<unsigned long long, YAML::Node> by_seq(const std::string& out) {
  std::map<unsigned long long, YAML::Node> m;
  for (const auto& n : json_lines(out)) m[n["seq"].as<unsigned long long>()] = n;
  return m;
}

// The samples both readers received are equal field for field, and there are at least `min`.
void expect_same_samples(const std::string& cyclone_out, const std::string& taugait_out,
                         const std::vector<std::string>& arrays, std::size_t min) {
  const auto ours = by_seq(taugait_out);
  std::size_t compared = 0;
  for (const auto& [seq, theirs] : by_seq(cyclone_out)) {
    const auto it = ours.find(seq);
    if (it == ours.end()) continue;
    ++compared;
    EXPECT_EQ(theirs["source"].as<std::string>(), it->second["source"].as<std::string>()) << "seq " << seq;
    for (const auto& a : arrays) {
      ASSERT_EQ(theirs[a].size(), it->second[a].size()) << a << " of seq " << seq;
      for (std::size_t i = 0; i < theirs[a].size(); ++i) {
        EXPECT_EQ(theirs[a][i].as<double>(), it->second[a][i].as<double>()) << a << "[" << i << "] of seq " << seq;
      }
    }
  }
  EXPECT_GE(compared, min) << "samples seen by both readers\ncyclone:\n"
                           << cyclone_out.substr(0, 400) << "\ntaugait:\n"
                           << taugait_out.substr(0, 400);
}

}  // namespace

TEST(Cyclone, ReadsJointStateFromTaugaitSimWithTheDefaultProfile) {
  auto sim = run_taugait({"sim"});
  auto ours = run_taugait({"topic", "echo", "rt/taugait/joint_state", "--count", "400", "--json"});
  auto theirs = cyclone({"sub", "joint_state", "100", "20"});
  const auto status = theirs.wait(30s);
  ASSERT_TRUE(status.has_value());
  ASSERT_EQ(*status, 0) << theirs.err() << "\nsim:\n" << sim.err();
  ASSERT_TRUE(ours.wait(30s).has_value()) << ours.err();
  const auto samples = json_lines(theirs.out());
  ASSERT_EQ(samples.size(), 100u);
  unsigned long long last = 0;
  for (const auto& s : samples) {
    EXPECT_EQ(s["source"].as<std::string>(), "sim");
    EXPECT_GT(s["seq"].as<unsigned long long>(), last);
    last = s["seq"].as<unsigned long long>();
  }
  expect_same_samples(theirs.out(), ours.out(), {"position", "velocity"}, 20);
}

TEST(Cyclone, ReadsOdometryFromTaugaitSim) {
  auto sim = run_taugait({"sim"});
  auto ours = run_taugait({"topic", "echo", "rt/taugait/odometry", "--count", "400", "--json"});
  auto theirs = cyclone({"sub", "odometry", "100", "20"});
  const auto status = theirs.wait(30s);
  ASSERT_TRUE(status.has_value());
  ASSERT_EQ(*status, 0) << theirs.err();
  ASSERT_TRUE(ours.wait(30s).has_value()) << ours.err();
  for (const auto& s : json_lines(theirs.out())) {
    const double qx = s["orientation"][0].as<double>(), qy = s["orientation"][1].as<double>(),
                 qz = s["orientation"][2].as<double>(), qw = s["orientation"][3].as<double>();
    EXPECT_NEAR(qx * qx + qy * qy + qz * qz + qw * qw, 1.0, 1e-9);  // a unit quaternion: decoded, not garbage
  }
  expect_same_samples(theirs.out(), ours.out(), {"position", "orientation"}, 20);
}

TEST(Cyclone, TaugaitToolsSeeAndEchoACycloneWriter) {
  auto writer = cyclone({"pub-joint-state", "20"});
  auto list = run_taugait({"topic", "list", "--wait", "3"});
  ASSERT_EQ(list.wait(20s), std::optional<int>(0)) << list.err();
  EXPECT_NE(list.out().find("rt/taugait/joint_state"), std::string::npos) << list.out();
  auto echo = run_taugait({"topic", "echo", "rt/taugait/joint_state", "--count", "5", "--json"});
  ASSERT_EQ(echo.wait(30s), std::optional<int>(0)) << echo.err();
  const auto samples = json_lines(echo.out());
  ASSERT_EQ(samples.size(), 5u) << echo.out();
  for (const auto& s : samples) {
    EXPECT_EQ(s["source"].as<std::string>(), "cyclone");
    const auto k = s["seq"].as<unsigned long long>();
    for (int j = 0; j < 9; ++j) {
      // The writer's own expression: the same IEEE operations give the same bits.
      EXPECT_EQ(s["position"][j].as<double>(), 0.125 * j + 0.001 * static_cast<double>(k)) << "joint " << j;
      EXPECT_EQ(s["velocity"][j].as<double>(), -0.5 * j);
    }
  }
}

// The matrix's other column, pinned: with XTypes TypeInformation announced, Cyclone 0.10 drops
// every taugait endpoint ("invalid parameter list ... pid 75 (TYPE_INFORMATION) invalid"). If a
// Cyclone upgrade starts accepting it, this test says so and the default can be revisited.
TEST(Cyclone, IgnoresTaugaitWritersThatAnnounceTypeInformation) {
  auto sim = run_taugait({"sim"}, {"TAUGAIT_DDS_TYPE_INFORMATION=1"});
  // The sim is up and publishing for taugait's own readers...
  auto ours = run_taugait({"topic", "echo", "rt/taugait/joint_state", "--count", "3", "--json"},
                          {"TAUGAIT_DDS_TYPE_INFORMATION=1"});
  ASSERT_EQ(ours.wait(30s), std::optional<int>(0)) << ours.err();
  // ...while Cyclone, given as long as the default case needs many times over, gets nothing,
  // and its discovery trace says why.
  const std::string trace = ::testing::TempDir() + "cyclone-type-information.log";
  std::remove(trace.c_str());
  auto theirs = cyclone(
      {"sub", "joint_state", "1", "6"},
      {"CYCLONEDDS_URI=<Tracing><Category>discovery,plist</Category><OutputFile>" + trace + "</OutputFile></Tracing>"});
  const auto status = theirs.wait(30s);
  ASSERT_TRUE(status.has_value());
  EXPECT_EQ(*status, 1) << theirs.out();
  EXPECT_TRUE(theirs.out().empty()) << theirs.out();
  std::ifstream in(trace);
  const std::string log((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(log.find("pid 75 (TYPE_INFORMATION) invalid"), std::string::npos) << log.substr(0, 2000);
  EXPECT_NE(log.find("Invalid PublicationBuiltinTopicData"), std::string::npos);
}

// The ROS 2 mirror, read as RViz would: ROS 2's type name, all-default QoS (shared ownership).
TEST(Cyclone, ReadsTheRosJointStatesMirrorWithDefaultQos) {
  auto sim = run_taugait({"sim"});
  auto ours = run_taugait({"topic", "echo", "rt/taugait/joint_state", "--count", "400", "--json"});
  auto theirs = cyclone({"sub", "joint_states", "100", "20"});
  ASSERT_EQ(theirs.wait(30s), std::optional<int>(0)) << theirs.err() << "\nsim:\n" << sim.err();
  ASSERT_TRUE(ours.wait(30s).has_value()) << ours.err();
  // The mirror carries the stamp of the joint_state it mirrors: pair them by it.
  std::map<std::pair<long, long>, YAML::Node> by_stamp;
  for (const auto& n : json_lines(ours.out())) by_stamp[{n["stamp_sec"].as<long>(), n["stamp_nanosec"].as<long>()}] = n;
  const std::vector<std::string> names = {"upper_left_hip",  "upper_left_knee",  "lower_left_hip",
                                          "lower_left_knee", "lower_right_hip",  "lower_right_knee",
                                          "upper_right_hip", "upper_right_knee", "midline"};
  std::size_t paired = 0;
  for (const auto& s : json_lines(theirs.out())) {
    ASSERT_EQ(s["name"].size(), 9u);
    ASSERT_EQ(s["position"].size(), 9u);
    EXPECT_EQ(s["frame_id"].as<std::string>(), "");
    for (std::size_t j = 0; j < 9; ++j) EXPECT_EQ(s["name"][j].as<std::string>(), names[j]);
    const auto it = by_stamp.find({s["stamp_sec"].as<long>(), s["stamp_nanosec"].as<long>()});
    if (it == by_stamp.end()) continue;
    ++paired;
    for (std::size_t j = 0; j < 9; ++j) {
      EXPECT_EQ(s["position"][j].as<double>(), it->second["position"][j].as<double>()) << names[j];
      EXPECT_EQ(s["velocity"][j].as<double>(), it->second["velocity"][j].as<double>()) << names[j];
    }
  }
  EXPECT_GE(paired, 20u);
}
