// `taugait sim` as another process answers joint commands with joint states, in both clocks;
// NaN commands are refused and counted, out-of-range ones clamped and flagged.
#include <gtest/gtest.h>

#include <cmath>
#include <thread>

#include <taugait/dds/endpoint.hpp>
#include <taugait/dds/participant.hpp>

#include "process.hpp"

namespace msg = taugait::msg;
namespace tdds = taugait::dds;
using taugait::test::Process;
using namespace std::chrono_literals;

namespace {

struct Peer {
  tdds::Participant participant{tdds::options_from_environment()};
  tdds::Writer<msg::JointCommand> commands{participant, msg::kJointCommandTopic};
  tdds::Reader<msg::JointState> states{participant, msg::kJointStateTopic};

  bool connect() { return commands.wait_for_readers(1, 20s) && states.wait_for_writers(1, 20s); }

  // Sends `cmd` (again every 100 ms: best effort may drop it) until a state answers it.
  std::optional<msg::JointState> exchange(const msg::JointCommand& cmd, std::uint64_t expect_command_seq) {
    const auto end = std::chrono::steady_clock::now() + 5s;
    while (std::chrono::steady_clock::now() < end) {
      commands.write(cmd);
      const auto resend = std::chrono::steady_clock::now() + 100ms;
      msg::JointState s;
      while (std::chrono::steady_clock::now() < resend) {
        while (states.take(s)) {
          if (s.command_seq() == expect_command_seq) return s;
        }
        std::this_thread::sleep_for(1ms);
      }
    }
    return std::nullopt;
  }
};

msg::JointCommand command(std::uint64_t seq, double hip0) {
  msg::JointCommand c;
  c.seq(seq);
  c.position()[0] = hip0;
  c.source("test");
  return c;
}

}  // namespace

TEST(SimNode, LockstepAnswersEveryCommand) {
  Process sim({taugait::test::taugait_bin(), "sim", "--clock", "lockstep"});
  Peer peer;
  ASSERT_TRUE(peer.connect()) << sim.err();
  std::uint64_t last_state_seq = 0;
  for (std::uint64_t seq = 1; seq <= 40; ++seq) {
    auto s = peer.exchange(command(seq, 0.01 * static_cast<double>(seq)), seq);
    ASSERT_TRUE(s) << "no state for command " << seq << "\n" << sim.err();
    EXPECT_EQ(s->source(), "sim");
    EXPECT_GT(s->seq(), last_state_seq);
    last_state_seq = s->seq();
    EXPECT_EQ(s->rejected_commands(), 0u);
  }
  // NaN: refused, counted; the state still comes (holding the last valid command, seq 40).
  auto bad = command(41, std::nan(""));
  auto s = peer.exchange(bad, 40);
  ASSERT_TRUE(s);
  EXPECT_GE(s->rejected_commands(), 1u);
  // Out of range: clamped to the joint limit and flagged.
  s = peer.exchange(command(42, 3.0), 42);
  ASSERT_TRUE(s);
  EXPECT_TRUE(s->error_flags()[0] & msg::JOINT_FLAG_COMMAND_CLAMPED);
  EXPECT_FALSE(s->error_flags()[1] & msg::JOINT_FLAG_COMMAND_CLAMPED);
  sim.signal(SIGTERM);
  EXPECT_EQ(sim.wait(10s).value_or(-1), 0) << sim.err();
  EXPECT_NE(sim.err().find("commands rejected"), std::string::npos);
}

TEST(SimNode, RealtimePublishesAt160HzAndFollowsCommands) {
  Process sim({taugait::test::taugait_bin(), "sim", "--clock", "realtime"});
  Peer peer;
  ASSERT_TRUE(peer.connect()) << sim.err();
  // Count states over one second.
  msg::JointState s;
  while (peer.states.take(s)) {
  }
  int count = 0;
  const auto end = std::chrono::steady_clock::now() + 1s;
  while (std::chrono::steady_clock::now() < end) {
    while (peer.states.take(s)) ++count;
    std::this_thread::sleep_for(2ms);
  }
  EXPECT_GT(count, 140);
  EXPECT_LT(count, 180);
  // Hold hip 0 at 0.5 rad for a second: the simulated servo gets there.
  for (int i = 0; i < 50; ++i) {
    peer.commands.write(command(static_cast<std::uint64_t>(i + 1), 0.5));
    std::this_thread::sleep_for(20ms);
  }
  while (peer.states.take(s)) {
  }
  std::this_thread::sleep_for(50ms);
  ASSERT_TRUE(peer.states.take(s) || (std::this_thread::sleep_for(50ms), peer.states.take(s)));
  EXPECT_NEAR(s.position()[0], 0.5, 0.05);
  EXPECT_GE(s.command_seq(), 45u);
  EXPECT_NEAR(s.position()[2], 0.0, 0.05);  // other joints hold zero
}
