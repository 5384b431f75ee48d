// `taugait sim`'s ROS 2 mirrors as a late-joining ROS tool sees them: the URDF latched on
// rt/robot_description, odom -> torso_a on rt/tf matching rt/taugait/odometry.
#include <gtest/gtest.h>

#include <yaml-cpp/yaml.h>

#include <fstream>
#include <iterator>
#include <map>
#include <sstream>
#include <thread>

#include "json_compare.hpp"
#include "process.hpp"

using taugait::test::json_lines;
using taugait::test::Process;
using taugait::test::taugait_bin;
using namespace std::chrono_literals;

namespace {

Process run_taugait(std::vector<std::string> args) {
  args.insert(args.begin(), taugait_bin());
  return Process(args);
}

YAML::Node first_json_line(const std::string& out) {
  const auto nodes = json_lines(out);
  return nodes.empty() ? YAML::Node() : nodes.front();
}

}  // namespace

TEST(RosMirrorTopics, ALateJoinerGetsTheUrdfOnRobotDescription) {
  auto sim = run_taugait({"sim"});
  std::this_thread::sleep_for(2s);  // the description was written long before this reader exists
  auto echo = run_taugait({"topic", "echo", "rt/robot_description", "--count", "1", "--json"});
  ASSERT_EQ(echo.wait(30s), std::optional<int>(0)) << echo.err();
  std::ifstream in(std::string(TAUGAIT_SOURCE_DIR) + "/configs/robot/quadratot.urdf");
  const std::string urdf((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(first_json_line(echo.out())["data"].as<std::string>(), urdf);
}

TEST(RosMirrorTopics, TfCarriesTheOdometryPoseFromOdomToTheRootLink) {
  auto sim = run_taugait({"sim"});
  // 5 s of odometry around tf's 0.3 s, so the two echoes overlap even when one of them is matched
  // seconds after the other (a loaded machine).
  auto odom = run_taugait({"topic", "echo", "rt/taugait/odometry", "--count", "800", "--json"});
  auto tf = run_taugait({"topic", "echo", "rt/tf", "--count", "50", "--json"});
  ASSERT_EQ(tf.wait(30s), std::optional<int>(0)) << tf.err();
  ASSERT_EQ(odom.wait(30s), std::optional<int>(0)) << odom.err();
  // Both carry the tick's stamp: pair them by it and compare the pose bit for bit.
  std::map<std::pair<long, long>, YAML::Node> odometry;
  for (const auto& o : json_lines(odom.out())) odometry[{o["stamp_sec"].as<long>(), o["stamp_nanosec"].as<long>()}] = o;
  std::size_t paired = 0;
  for (const auto& m : json_lines(tf.out())) {
    ASSERT_EQ(m["transforms"].size(), 1u);
    const auto t = m["transforms"][0];
    EXPECT_EQ(t["header"]["frame_id"].as<std::string>(), "odom");
    EXPECT_EQ(t["child_frame_id"].as<std::string>(), "torso_a");
    const auto it = odometry.find({t["header"]["stamp"]["sec"].as<long>(), t["header"]["stamp"]["nanosec"].as<long>()});
    if (it == odometry.end()) continue;
    ++paired;
    const auto& o = it->second;
    EXPECT_EQ(t["transform"]["translation"]["x"].as<double>(), o["position"][0].as<double>());
    EXPECT_EQ(t["transform"]["translation"]["z"].as<double>(), o["position"][2].as<double>());
    EXPECT_EQ(t["transform"]["rotation"]["x"].as<double>(), o["orientation"][0].as<double>());
    EXPECT_EQ(t["transform"]["rotation"]["w"].as<double>(), o["orientation"][3].as<double>());
  }
  EXPECT_GE(paired, 10u);
}

TEST(RosMirrorTopics, NoMirrorsWithTheFlag) {
  auto sim = run_taugait({"sim", "--no-ros-mirror"});
  auto echo = run_taugait({"topic", "echo", "rt/joint_states", "--count", "1", "--json", "--timeout", "4"});
  const auto status = echo.wait(30s);
  ASSERT_TRUE(status.has_value());
  EXPECT_EQ(*status, 1) << echo.out();
  EXPECT_NE(echo.err().find("no writer appeared on 'rt/joint_states'"), std::string::npos) << echo.err();
}
