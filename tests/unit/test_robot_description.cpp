// What rt/taugait/robot_description says, and how a peer tells that it names another robot.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>

#include <taugait/robot/robot.hpp>
#include <taugait/robot_dds/robot_description.hpp>

namespace {

namespace rd = taugait::robot_dds;

TEST(RobotDescription, NamesTheSeamsJointsInOrder) {
  const auto d = rd::describe_robot("quadratot", taugait::robot::quadratot_joint_names(), "sim");
  ASSERT_EQ(d.joint_names().size(), taugait::robot::kQuadratotJoints);
  for (std::size_t j = 0; j < d.joint_names().size(); ++j)
    EXPECT_EQ(d.joint_names()[j].to_string(), taugait::robot::kQuadratotJointNames[j]);
  EXPECT_EQ(rd::robot_description_problem(d, taugait::robot::quadratot_joint_names()), "");
}

TEST(RobotDescription, AnotherRobotIsNamed) {
  auto d = rd::describe_robot("hexapod", taugait::robot::quadratot_joint_names(), "sim");
  d.joint_names().resize(18, "leg");
  EXPECT_EQ(rd::robot_description_problem(d, taugait::robot::quadratot_joint_names()),
            "'hexapod' from 'sim' has 18 joints; this robot has 9");
  d = rd::describe_robot("quadratot", taugait::robot::quadratot_joint_names(), "bridge");
  d.joint_names()[8] = "tail";
  EXPECT_EQ(rd::robot_description_problem(d, taugait::robot::quadratot_joint_names()),
            "joint 8 is 'tail' in 'quadratot' from 'bridge'; here it is 'midline'");
}

TEST(RobotDescription, TheRobotsNameComesFromItsUrdf) {
  EXPECT_EQ(rd::urdf_robot_name(std::string(TAUGAIT_SOURCE_DIR) + "/configs/robot/quadratot.urdf"), "quadratot");
  const auto bad = std::filesystem::path(::testing::TempDir()) / "not-a-robot.urdf";
  std::ofstream(bad) << "<robot name='x'><link></robot>";
  try {
    rd::urdf_robot_name(bad);
    FAIL() << "a broken URDF was read";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(bad.string()), std::string::npos) << e.what();
  }
}

}  // namespace
