// The robot seam to and from the joint messages: every per-joint sequence must hold the robot's
// joint count, and recordings of the nine-array form (made before the messages carried
// sequences; tests/data/nine-array-joints.mcap was recorded by such a build) still decode.
#include <gtest/gtest.h>

#include <fastdds/rtps/common/SerializedPayload.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>
#include <limits>
#include <string>

#include <taugait/msg/type_support.hpp>
#include <taugait/recording/mcap.hpp>
#include <taugait/robot_dds/conversions.hpp>
#include <taugait/robot_dds/legacy_joint_messages.hpp>

#include "sample_messages.hpp"

namespace {

namespace msg = taugait::msg;
namespace rd = taugait::robot_dds;
namespace rec = taugait::recording;
namespace robot = taugait::robot;

template <class T>
bool decode(const std::vector<std::uint8_t>& bytes, T& out) {
  typename msg::TypeSupport<T>::PubSubType type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(static_cast<std::uint32_t>(bytes.size()));
  std::memcpy(payload.data, bytes.data(), bytes.size());
  payload.length = static_cast<std::uint32_t>(bytes.size());
  return type.deserialize(&payload, &out);
}

robot::RobotState some_state() {
  robot::RobotState s = robot::sized_state(robot::kQuadratotJoints);
  s.command_seq = 41;
  for (std::size_t j = 0; j < robot::kQuadratotJoints; ++j) {
    s.position[j] = 0.1 * static_cast<double>(j);
    s.velocity[j] = -0.2 * static_cast<double>(j);
    s.load[j] = 0.03 * static_cast<double>(j);
    s.temperature[j] = 30.0 + static_cast<double>(j);
    s.voltage[j] = 11.5;
    s.error_flags[j] = static_cast<std::uint16_t>(1u << j);
  }
  return s;
}

TEST(Conversions, AStateRoundTripsThroughTheMessage) {
  const robot::RobotState s = some_state();
  const msg::JointState m = rd::to_joint_state(s, 5, 2, "sim");
  ASSERT_EQ(m.position().size(), robot::kQuadratotJoints);
  ASSERT_EQ(m.error_flags().size(), robot::kQuadratotJoints);
  const auto back = rd::check_joint_state(m, robot::kQuadratotJoints);
  ASSERT_TRUE(back.state) << back.problem;
  EXPECT_EQ(back.state->position, s.position);
  EXPECT_EQ(back.state->velocity, s.velocity);
  EXPECT_EQ(back.state->load, s.load);
  EXPECT_EQ(back.state->temperature, s.temperature);
  EXPECT_EQ(back.state->voltage, s.voltage);
  EXPECT_EQ(back.state->error_flags, s.error_flags);
  EXPECT_EQ(back.state->command_seq, 41u);
}

TEST(Conversions, ACommandRoundTripsWithAndWithoutSpeed) {
  robot::JointTargets t = robot::zero_targets(robot::kQuadratotJoints);
  t.seq = 9;
  t.position[8] = -0.75;
  const msg::JointCommand plain = rd::to_command(t, "controller");
  EXPECT_TRUE(plain.speed().empty()) << "no speed: nothing sent for it";
  auto back = rd::check_command(plain, robot::kQuadratotJoints);
  ASSERT_TRUE(back.targets) << back.problem;
  EXPECT_EQ(back.targets->position, t.position);
  EXPECT_FALSE(back.targets->speed);

  t.speed = robot::JointArray(robot::kQuadratotJoints);
  t.speed->fill(2.5);
  back = rd::check_command(rd::to_command(t, "controller"), robot::kQuadratotJoints);
  ASSERT_TRUE(back.targets && back.targets->speed) << back.problem;
  EXPECT_EQ(*back.targets->speed, *t.speed);
}

TEST(Conversions, AnotherJointCountIsRefusedByName) {
  for (std::size_t n : {0u, 8u, 18u, 32u}) {
    const auto c = rd::check_command(taugait::test::joint_command(n), robot::kQuadratotJoints);
    EXPECT_FALSE(c.targets) << n;
    EXPECT_EQ(c.problem, "position has " + std::to_string(n) + " values; the robot has 9 joints");
  }
  EXPECT_EQ(rd::joint_count_problem("position", 1, 2), "position has 1 value; the robot has 2 joints");
  EXPECT_EQ(rd::joint_count_problem("position", 2, 1), "position has 2 values; the robot has 1 joint");
  EXPECT_EQ(rd::joint_count_problem("position", 9, 9), "");

  msg::JointCommand speed = taugait::test::joint_command();
  speed.has_speed(true);  // but no speed values
  EXPECT_EQ(rd::check_command(speed, robot::kQuadratotJoints).problem, "speed has 0 values; the robot has 9 joints");
  speed.has_speed(false);
  speed.speed().assign(18, 1.0);  // unused, yet of another robot: refused too
  EXPECT_EQ(rd::check_command(speed, robot::kQuadratotJoints).problem, "speed has 18 values; the robot has 9 joints");

  msg::JointState s = taugait::test::joint_state();
  EXPECT_TRUE(rd::check_joint_state(s, robot::kQuadratotJoints).state);
  s.voltage().resize(18);
  const auto refused = rd::check_joint_state(s, robot::kQuadratotJoints);
  EXPECT_FALSE(refused.state);
  EXPECT_EQ(refused.problem, "voltage has 18 values; the robot has 9 joints");
  EXPECT_FALSE(rd::check_joint_state(msg::JointState{}, robot::kQuadratotJoints).state) << "an empty state is no state";
}

TEST(Conversions, ANonFiniteValueIsStillNamed) {
  msg::JointCommand c = taugait::test::joint_command();
  c.position()[3] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(rd::check_command(c, robot::kQuadratotJoints).problem, "position[3] is NaN");
}

TEST(LegacyJointMessages, ARecordingOfTheNineArrayFormDecodesInTodaysLayout) {
  auto contents = rec::read_mcap(std::string(TAUGAIT_SOURCE_DIR) + "/tests/data/nine-array-joints.mcap");
  std::map<std::uint16_t, std::string> topic;
  for (const auto& [id, ch] : contents.channels) topic[id] = ch.topic;
  std::size_t legacy_schemas = 0;
  for (const auto& [id, s] : contents.schemas) legacy_schemas += rd::is_nine_array_joint_schema(s);
  ASSERT_EQ(legacy_schemas, 2u) << "the fixture holds JointState and JointCommand of the old form";

  // Read as today's types without the upgrade, the old bytes do not decode.
  std::size_t undecodable_before = 0;
  for (const auto& m : contents.messages) {
    msg::JointState s;
    if (topic[m.channel_id] == "rt/taugait/joint_state" && !decode(m.data, s)) ++undecodable_before;
  }
  EXPECT_GT(undecodable_before, 0u);

  const auto up = rd::upgrade_nine_array_recording(contents);
  EXPECT_EQ(up.channels, 2u);
  EXPECT_EQ(up.failed, 0u);
  for (const auto& [id, s] : contents.schemas) EXPECT_FALSE(rd::is_nine_array_joint_schema(s)) << s.name;

  std::size_t states = 0, commands = 0, answered = 0;
  for (const auto& m : contents.messages) {
    if (topic[m.channel_id] == "rt/taugait/joint_state") {
      msg::JointState s;
      ASSERT_TRUE(decode(m.data, s));
      const auto checked = rd::check_joint_state(s, robot::kQuadratotJoints);
      ASSERT_TRUE(checked.state) << checked.problem;
      EXPECT_EQ(s.source().to_string(), "sim");
      for (double t : s.temperature()) EXPECT_TRUE(std::isfinite(t));
      answered += s.command_seq() == 7;
      ++states;
    } else if (topic[m.channel_id] == "rt/taugait/joint_command") {
      msg::JointCommand c;
      ASSERT_TRUE(decode(m.data, c));
      const auto checked = rd::check_command(c, robot::kQuadratotJoints);
      ASSERT_TRUE(checked.targets) << checked.problem;
      EXPECT_EQ(c.seq(), 7u);
      EXPECT_EQ(c.source().to_string(), "legacy");
      EXPECT_EQ(checked.targets->position[0], 0.25);
      EXPECT_EQ(checked.targets->position[1], -0.5);
      EXPECT_EQ(checked.targets->position[8], 0.125);
      ASSERT_TRUE(checked.targets->speed);
      EXPECT_EQ((*checked.targets->speed)[4], 1.0);
      ++commands;
    }
  }
  EXPECT_EQ(states + commands, up.messages);
  EXPECT_GT(states, 100u);
  EXPECT_GT(commands, 5u);
  EXPECT_GT(answered, 0u) << "the simulator's states quote the recorded command";
}

TEST(LegacyJointMessages, TodaysRecordingsAreLeftAlone) {
  rec::McapContents c;
  c.schemas[1] = {"taugait/msg/JointState", "ros2msg", "float64[<=32] position\n"};
  c.channels[0] = {1, "rt/taugait/joint_state", "cdr", {}};
  c.messages.push_back({0, 1, 0, 0, {0, 1, 0, 0, 1, 2, 3}});
  const auto before = c.messages.front().data;
  const auto up = rd::upgrade_nine_array_recording(c);
  EXPECT_EQ(up.channels, 0u);
  EXPECT_EQ(c.messages.front().data, before);
}

TEST(LegacyJointMessages, ACutMessageIsCountedAndLeftAsItWas) {
  rec::McapContents c;
  c.schemas[1] = {"taugait/msg/JointCommand", "ros2msg", "int32 stamp_sec\nfloat64[9] position\n"};
  c.channels[0] = {1, "rt/taugait/joint_command", "cdr", {}};
  c.messages.push_back({0, 1, 0, 0, {0, 1, 0, 0, 1, 2, 3}});  // an encapsulation header and 3 bytes
  const auto up = rd::upgrade_nine_array_recording(c);
  EXPECT_EQ(up.channels, 1u);
  EXPECT_EQ(up.messages, 0u);
  EXPECT_EQ(up.failed, 1u);
  EXPECT_EQ(c.messages.front().data.size(), 7u);
}

}  // namespace

namespace {

std::vector<std::uint8_t> corpus_file(const std::string& name) {
  std::ifstream in(std::string(TAUGAIT_SOURCE_DIR) + "/tests/fuzz/corpus/legacy_joints/" + name, std::ios::binary);
  const std::vector<char> bytes((std::istreambuf_iterator<char>(in)), {});
  return {bytes.begin() + 1, bytes.end()};  // the first byte picks the type for the fuzz target
}

}  // namespace

// The fuzz seeds were written by Python's struct module, following the plain-CDR rules by hand
// (tests/fuzz/corpus/legacy_joints): a second encoder of the nine-array form besides the old build.
TEST(LegacyJointMessages, HandEncodedNineArrayMessagesUpgrade) {
  const auto c = rd::upgrade_nine_array_message("taugait/msg/JointCommand", corpus_file("command_with_speed"));
  ASSERT_TRUE(c.has_value());
  msg::JointCommand cmd;
  ASSERT_TRUE(decode(*c, cmd));
  EXPECT_EQ(cmd.stamp_sec(), -5);
  EXPECT_EQ(cmd.stamp_nanosec(), 999999999u);
  EXPECT_EQ(cmd.seq(), 7u);
  ASSERT_EQ(cmd.position().size(), 9u);
  EXPECT_EQ(cmd.position()[8], 2.0);
  EXPECT_TRUE(cmd.has_speed());
  EXPECT_EQ(cmd.speed(), std::vector<double>(9, 1.0));
  EXPECT_EQ(cmd.source().to_string(), "legacy");

  const auto s = rd::upgrade_nine_array_message("taugait/msg/JointState", corpus_file("state"));
  ASSERT_TRUE(s.has_value());
  msg::JointState st;
  ASSERT_TRUE(decode(*s, st));
  EXPECT_EQ(st.command_seq(), 4u);
  EXPECT_EQ(st.position()[3], 3.0);
  EXPECT_EQ(st.voltage()[2], 0.4 + 2);
  EXPECT_EQ(st.error_flags()[8], 256);
  EXPECT_EQ(st.rejected_commands(), 7u);
  EXPECT_EQ(st.source().to_string(), "sim");
  EXPECT_FALSE(rd::upgrade_nine_array_message("taugait/msg/JointState", corpus_file("state_cut")).has_value());
}
