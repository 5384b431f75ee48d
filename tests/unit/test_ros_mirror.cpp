// The ROS 2 mirrors' conversions: joint names in servo order, the base pose as odom -> root link.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fastdds/rtps/common/SerializedPayload.h>

#include <fstream>
#include <sstream>

#include <taugait/msg/type_support.hpp>
#include <taugait/robot_dds/ros_mirror.hpp>

namespace rd = taugait::robot_dds;
namespace robot = taugait::robot;

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

namespace {

robot::RobotState sample_state() {
  robot::RobotState s = robot::sized_state(robot::kQuadratotJoints);
  for (std::size_t j = 0; j < robot::kQuadratotJoints; ++j) {
    s.position[j] = 0.1 * static_cast<double>(j);
    s.velocity[j] = -0.2 * static_cast<double>(j);
    s.load[j] = 0.01 * static_cast<double>(j);
  }
  return s;
}

std::string quadratot_urdf() {
  std::ifstream in(std::string(TAUGAIT_SOURCE_DIR) + "/configs/robot/quadratot.urdf");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

TEST(RosMirror, JointStateNamesTheUrdfJointsInServoOrder) {
  const auto m = rd::to_ros_joint_state(sample_state(), robot::quadratot_joint_names(), 12, 34);
  EXPECT_EQ(m.header().stamp().sec(), 12);
  EXPECT_EQ(m.header().stamp().nanosec(), 34u);
  EXPECT_EQ(m.header().frame_id(), "");
  ASSERT_EQ(m.name().size(), robot::kQuadratotJoints);
  ASSERT_EQ(m.position().size(), robot::kQuadratotJoints);
  ASSERT_EQ(m.velocity().size(), robot::kQuadratotJoints);
  ASSERT_EQ(m.effort().size(), robot::kQuadratotJoints);
  EXPECT_EQ(m.name()[0], "upper_left_hip");
  for (std::size_t j = 0; j < robot::kQuadratotJoints; ++j) {
    EXPECT_EQ(m.name()[j], robot::kQuadratotJointNames[j]);
    EXPECT_EQ(m.position()[j], 0.1 * static_cast<double>(j));
    EXPECT_EQ(m.velocity()[j], -0.2 * static_cast<double>(j));
    EXPECT_EQ(m.effort()[j], 0.01 * static_cast<double>(j));
  }
  // Every name is a joint of the shipped URDF.
  const std::string urdf = quadratot_urdf();
  for (const auto& n : m.name()) EXPECT_NE(urdf.find("<joint name=\"" + n + "\""), std::string::npos) << n;
}

TEST(RosMirror, TfIsTheBasePoseFromOdomToTheRootLink) {
  robot::RobotState s = sample_state();
  EXPECT_FALSE(rd::to_ros_tf(s, "odom", "torso_a", 1, 2).has_value()) << "no base pose, no transform";
  s.base = robot::BasePose{{1.5, -2.0, 0.25}, {0.0, 0.0, 0.6, 0.8}, {}, {}};
  const auto tf = rd::to_ros_tf(s, "odom", "torso_a", 1, 2);
  ASSERT_TRUE(tf.has_value());
  ASSERT_EQ(tf->transforms().size(), 1u);
  const auto& t = tf->transforms()[0];
  EXPECT_EQ(t.header().frame_id(), "odom");
  EXPECT_EQ(t.child_frame_id(), "torso_a");
  EXPECT_EQ(t.transform().translation().x(), 1.5);
  EXPECT_EQ(t.transform().translation().y(), -2.0);
  EXPECT_EQ(t.transform().translation().z(), 0.25);
  EXPECT_EQ(t.transform().rotation().z(), 0.6);
  EXPECT_EQ(t.transform().rotation().w(), 0.8);
}

TEST(RosMirror, RootLinkComesFromTheUrdf) {
  EXPECT_EQ(rd::urdf_root_link(quadratot_urdf(), "quadratot.urdf"), "torso_a");
  EXPECT_THAT([&] { rd::urdf_root_link("<robot name='x'><oops/>", "broken.urdf"); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("broken.urdf")))
      << "a broken URDF was accepted";
}

// The bytes ROS 2 readers decode, laid out by hand from the CDR rules and sensor_msgs/JointState
// (header.stamp.sec, .nanosec, header.frame_id, name[], position[], velocity[], effort[]).
TEST(RosMirror, JointStateSerialisesAsRos2Cdr) {
  sensor_msgs::msg::JointStateMessage m;
  m.header().stamp().sec(7);
  m.header().stamp().nanosec(9);
  m.header().frame_id("");
  m.name({"a"});
  m.position({0.5});
  m.velocity({});
  m.effort({});
  taugait::msg::TypeSupport<sensor_msgs::msg::JointStateMessage>::PubSubType pst;
  EXPECT_EQ(std::string(pst.getName()), "sensor_msgs::msg::dds_::JointState_");
  eprosima::fastrtps::rtps::SerializedPayload_t payload(pst.getSerializedSizeProvider(&m)());
  ASSERT_TRUE(pst.serialize(&m, &payload));
  const std::vector<std::uint8_t> expected = {
      0x00, 0x01, 0x00, 0x00,                            // encapsulation: CDR little endian
      7,    0,    0,    0,    9, 0, 0,    0,             // stamp
      1,    0,    0,    0,    0,                         // frame_id "" (length 1: the NUL)
      0,    0,    0,                                     // pad to 4
      1,    0,    0,    0,    2, 0, 0,    0,    'a', 0,  // name: 1 string "a"
      0,    0,                                           // pad to 4
      1,    0,    0,    0,                               // position: 1 double, at offset 32 (aligned to 8)
      0,    0,    0,    0,    0, 0, 0xe0, 0x3f,          // 0.5
      0,    0,    0,    0,                               // velocity: none
      0,    0,    0,    0,                               // effort: none
  };
  ASSERT_EQ(payload.length, expected.size());
  EXPECT_EQ(std::vector<std::uint8_t>(payload.data, payload.data + payload.length), expected);
}
