// What `taugait view --replay` plays, from a `run --csv` file and from an MCAP recording with a
// hot swap in it.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fastdds/rtps/common/SerializedPayload.h>
#include <nlohmann/json.hpp>

#include <fstream>

#include <taugait/msg/topics.hpp>
#include <taugait/msg/type_support.hpp>
#include <taugait/recording/mcap.hpp>
#include <taugait/sim/signals_csv.hpp>
#include <taugait/view/replay_timeline.hpp>
#include "sample_messages.hpp"

using namespace taugait;

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

namespace {

template <class T>
std::vector<std::uint8_t> cdr(const T& sample) {
  typename msg::TypeSupport<T>::PubSubType type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.getSerializedSizeProvider(const_cast<T*>(&sample))());
  EXPECT_TRUE(type.serialize(const_cast<T*>(&sample), &payload));
  return {payload.data, payload.data + payload.length};
}

}  // namespace

TEST(ReplayTimeline, ACsvFileGivesItsRowsAndPoses) {
  sim::TrialSignals s;
  for (int k = 0; k < 3; ++k) {
    s.time.push_back(0.5 + k / 160.0);
    robot::JointArray command(robot::kQuadratotJoints), position(robot::kQuadratotJoints);
    command[0] = 0.1 * k;
    position[0] = 0.2 * k;
    s.command.push_back(command);
    s.position.push_back(position);
    s.base_position.push_back({0.01 * k, 0, 0.15});
    s.base_orientation.push_back({0, 0, 0.1, std::sqrt(1 - 0.01)});
  }
  const std::string path = ::testing::TempDir() + "/replay.csv";
  {
    std::ofstream out(path);
    sim::write_signals_csv(out, s, {std::begin(robot::kQuadratotJointNames), std::end(robot::kQuadratotJointNames)});
  }
  const auto t = view::load_replay(path, taugait::robot::quadratot_joint_names());
  ASSERT_EQ(t.time.size(), 3u);
  EXPECT_EQ(t.time[0], 0.0) << "time starts at the first row";
  EXPECT_EQ(t.time[2], s.time[2] - s.time[0]);
  EXPECT_EQ(t.position[2][0], s.position[2][0]);
  ASSERT_TRUE(t.command);
  EXPECT_EQ((*t.command)[1][0], s.command[1][0]);
  EXPECT_TRUE(t.has_orientation);
  EXPECT_EQ(t.base_orientation[1], s.base_orientation[1]);
  const auto j = nlohmann::json::parse(view::replay_json(t));
  EXPECT_EQ(j["position"].size(), 3u);
  EXPECT_EQ(j["sources"], nlohmann::json::array({"sim"}));
}

TEST(ReplayTimeline, AnMcapRecordingPosesEachJointStateWithTheNewestOdometryAndNamesEverySource) {
  const std::string path = ::testing::TempDir() + "/replay.mcap";
  {
    recording::McapWriter w(path, recording::Compression::zstd);
    const auto schema = w.add_schema({"taugait/msg/JointState", "ros2msg", "int32 stamp_sec\n"});
    const auto states = w.add_channel({schema, std::string(msg::kJointStateTopic), "cdr", {}});
    const auto odom = w.add_channel({schema, std::string(msg::kOdometryTopic), "cdr", {}});
    const std::uint64_t t0 = 1'700'000'000'000'000'000ull;
    for (std::uint32_t k = 0; k < 10; ++k) {
      msg::Odometry o;
      o.position()[0] = 0.01 * k;
      o.orientation() = {0, 0, 0, 1};
      w.write({odom, k, t0 + k * 6'250'000ull, 0, cdr(o)});
      msg::JointState s = taugait::test::joint_state();
      s.seq(k);
      s.position()[3] = 0.1 * k;
      s.source(k < 6 ? "sim" : "bridge");  // a hot swap at the sixth state
      w.write({states, k, t0 + k * 6'250'000ull + 1000, 0, cdr(s)});
    }
    w.close();
  }
  const auto t = view::load_replay(path, taugait::robot::quadratot_joint_names());
  ASSERT_EQ(t.time.size(), 10u);
  EXPECT_NEAR(t.time[9], 9 * 0.00625, 1e-12);
  EXPECT_EQ(t.position[7][3], 0.1 * 7);
  EXPECT_EQ(t.base_position[7][0], 0.01 * 7) << "the odometry received just before the state";
  EXPECT_FALSE(t.command) << "no joint_command channel";
  EXPECT_EQ(t.sources, (std::vector<std::string>{"sim", "bridge"}));
  EXPECT_EQ(t.source[5], 0);
  EXPECT_EQ(t.source[6], 1);
  EXPECT_EQ(t.undecodable, 0u);
}

// Recorded while the joint messages were arrays of nine: replayed in today's layout, every state
// a row (none undecodable), posed with the recorded command.
TEST(ReplayTimeline, ANineArrayRecordingReplays) {
  const auto t = view::load_replay(std::string(TAUGAIT_SOURCE_DIR) + "/tests/data/nine-array-joints.mcap",
                                   taugait::robot::quadratot_joint_names());
  EXPECT_GT(t.time.size(), 100u);
  EXPECT_EQ(t.undecodable, 0u);
  ASSERT_TRUE(t.command.has_value());
  EXPECT_EQ(t.command->back()[0], 0.25);
  EXPECT_EQ(t.command->back()[8], 0.125);
  EXPECT_TRUE(t.has_base);
}

TEST(ReplayTimeline, AFileThatCannotBePlayedIsNamed) {
  const std::string path = ::testing::TempDir() + "/not-a-trial.txt";
  std::ofstream(path) << "hello\n";
  EXPECT_THAT([&] { view::load_replay(path, taugait::robot::quadratot_joint_names()); },
              ThrowsMessage<std::invalid_argument>(HasSubstr(path)));
  EXPECT_THROW(view::load_replay(::testing::TempDir() + "/missing.mcap", taugait::robot::quadratot_joint_names()),
               std::invalid_argument);
  const std::string empty = ::testing::TempDir() + "/no-states.mcap";
  {
    recording::McapWriter w(empty, recording::Compression::none);
    w.close();
  }
  EXPECT_THAT([&] { view::load_replay(empty, taugait::robot::quadratot_joint_names()); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("no rt/taugait/joint_state channel")));
}
