// Hot swap: with the simulator running, a hardware bridge (on the virtual AX-12A bus, or on
// X-series servos over Protocol 2.0) that appears owns rt/taugait/joint_state without anything
// restarting; when it is killed the simulator owns it again. Both hand-overs are measured, with
// and without shared memory.
#include <gtest/gtest.h>

#include <map>

#include <csignal>
#include <cstdlib>
#include <string>
#include <thread>
#include <vector>

#include <taugait/dds/endpoint.hpp>
#include <taugait/dds/participant.hpp>

#include "process.hpp"
#include "scoped_env.hpp"

namespace msg = taugait::msg;
namespace tdds = taugait::dds;
using taugait::test::Process;
using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;

namespace {

// Reads joint_state with the controller's QoS (state role) and reports the owner changes.
struct Watcher {
  tdds::Participant participant{tdds::options_from_environment()};
  tdds::Reader<msg::JointState> states{participant, msg::kJointStateTopic};
  std::string owner;
  std::map<std::string, std::size_t> joints;  // each source's joint count, from its last state
  Clock::time_point last_sample;
  // Polls until a sample from `who` arrives (true) or `timeout`; `gap` gets the time since the
  // previous owner's last sample.
  bool wait_for_owner(const std::string& who, std::chrono::milliseconds timeout, double* gap_ms) {
    const auto end = Clock::now() + timeout;
    msg::JointState s;
    while (Clock::now() < end) {
      while (states.take(s)) {
        const auto now = Clock::now();
        joints[s.source().to_string()] = s.position().size();
        if (s.source().to_string() == who && owner != who) {
          if (gap_ms) *gap_ms = std::chrono::duration<double, std::milli>(now - last_sample).count();
          owner = who;
          last_sample = now;
          return true;
        }
        owner = s.source().to_string();
        last_sample = now;
      }
      std::this_thread::sleep_for(200us);
    }
    return false;
  }
};

}  // namespace

// Run once per participant profile: `loopback` (user data over shared memory, the default) and
// `loopback-udp` (none). Every process of the test, and its own watcher, use the profile.
class HotSwap : public ::testing::TestWithParam<const char*> {
 protected:
  void SetUp() override { setenv("TAUGAIT_DDS_PROFILE", GetParam(), 1); }
  void TearDown() override { unsetenv("TAUGAIT_DDS_PROFILE"); }
};

namespace {
// The whole swap: simulator and controller up, an emulator and a bridge over it appear and take
// joint_state, the bridge is killed and the simulator takes it back. `emulator_args` and
// `bridge_args` choose the bus (AX-12A by default).
void hot_swap(bool shared_memory, const std::vector<std::string>& emulator_args,
              const std::vector<std::string>& bridge_args, std::size_t joints = 9) {
  Process sim({taugait::test::taugait_bin(), "sim"});
  // A controller drives the robot throughout (no genome: it holds the zero pose at 160 Hz).
  Process controller({taugait::test::taugait_bin(), "controller", "--hold-zero"});
  Watcher w;
  ASSERT_TRUE(w.wait_for_owner("sim", 20s, nullptr)) << sim.err();
  std::vector<std::string> emulator_command{taugait::test::taugait_bin(), "emulator"};
  emulator_command.insert(emulator_command.end(), emulator_args.begin(), emulator_args.end());
  Process emulator(emulator_command);
  ASSERT_TRUE(emulator.wait_for_stdout("/dev/pts/", 10s)) << emulator.err();
  const std::string pty = emulator.out().substr(0, emulator.out().find('\n'));
  std::vector<std::string> bridge_command{taugait::test::taugait_bin(), "bridge", "--port", pty};
  bridge_command.insert(bridge_command.end(), bridge_args.begin(), bridge_args.end());
  Process bridge(bridge_command);
  double take_over = 0, hand_back = 0;
  ASSERT_TRUE(w.wait_for_owner("bridge", 20s, &take_over)) << bridge.err();
  // It keeps the topic while it lives: half a second without the simulator's states. A take-back
  // is the ownership rule at work, not a fault, when the bridge's states came further apart than
  // the 12.5 ms deadline (a loaded machine; 1 ms of margin for this watcher's polling): the
  // bridge then retakes the topic with its next state, and the half second starts again, 3 times
  // at most. A take-back from a bridge whose states were on time fails at once.
  for (int late = 0;; ++late) {
    double gap = 0;
    if (!w.wait_for_owner("sim", 500ms, &gap)) break;
    ASSERT_GE(gap, 12.5 - 1) << "the simulator took joint_state back from a live bridge whose states were " << gap
                             << " ms apart\nbridge:\n"
                             << bridge.err();
    std::cout << "the bridge's states came " << gap << " ms apart: the deadline gave the topic back to the simulator\n";
    ASSERT_LT(late, 2) << "the bridge's states were late 3 times: too loaded to test the hot swap\nbridge:\n"
                       << bridge.err();
    ASSERT_TRUE(w.wait_for_owner("bridge", 2s, nullptr)) << bridge.err();
  }
  ASSERT_EQ(w.owner, "bridge");
  EXPECT_EQ(w.joints["bridge"], joints);
  EXPECT_EQ(w.joints["sim"], joints);
  bridge.signal(SIGKILL);
  const auto killed = Clock::now();
  ASSERT_TRUE(w.wait_for_owner("sim", 5s, &hand_back));
  const double since_kill = std::chrono::duration<double, std::milli>(Clock::now() - killed).count();
  std::cout << "take-over gap " << take_over << " ms; after SIGKILL of the bridge the simulator's states return in "
            << since_kill << " ms (gap " << hand_back << " ms; the control period is 6.25 ms)\n";
  // Driven by the 12.5 ms deadline, so typically 2-3 control periods (the README's measured
  // figures come from this line's output). The bound is 6 periods: this VM's scheduler has been
  // seen to add 8 ms to a 3-period hand-back; anything driven by a lease (seconds) still fails.
  // On a failure the participants' logs say whether the sim itself stalled (its clock warns of
  // skipped ticks) or the reader waited on the bridge's lease (about 1 s) instead of the deadline.
  EXPECT_LT(take_over, 6 * 6.25) << "sim:\n" << sim.err() << "\nbridge:\n" << bridge.err();
  // With shared memory one exception is known and bounded: a bridge killed while it held the
  // lock of a reader's shared-memory port blocks every other writer to that port until Fast
  // DDS's interprocess lock times out (1000 ms, fixed when Fast DDS is built); then the port is
  // rebuilt. bench/kill_stall.sh measures it: 2 of 120 kills of a flooding writer. Without
  // shared memory it cannot happen, so there the bound has no exception.
  const bool lock_stall = shared_memory && since_kill >= 1000 && since_kill < 1500;
  if (lock_stall)
    std::cout << "hand-back stalled by the shared-memory port lock of the killed bridge (" << since_kill
              << " ms): Fast DDS's 1000 ms interprocess lock timeout, not the deadline\n";
  else
    EXPECT_LT(since_kill, 6 * 6.25) << "the watcher saw " << w.states.counters().deadline_missed
                                    << " missed deadlines and " << w.states.counters().liveliness_changes
                                    << " liveliness changes\nsim:\n"
                                    << sim.err() << "\ncontroller:\n"
                                    << controller.err();
  // Nothing restarted: the controller ran through both hand-overs.
  EXPECT_FALSE(controller.wait(0ms).has_value())
      << controller.err();  // the 12.5 ms deadline of the state role drives the fail-over
}
}  // namespace

TEST_P(HotSwap, TheBridgeTakesJointStateAndTheSimulatorTakesItBack) {
  hot_swap(std::string(GetParam()) == "loopback", {}, {});
}

// The same with an X-series robot: nine XL430-W250 on Protocol 2.0 at 1 Mbps.
TEST_P(HotSwap, AnXSeriesBridgeTakesJointStateAndTheSimulatorTakesItBack) {
  hot_swap(std::string(GetParam()) == "loopback",
           {"--model", "xl430", "--ids", "1", "2", "3", "4", "5", "6", "7", "8", "9", "--baud", "1000000"},
           {"--config", std::string(TAUGAIT_SOURCE_DIR) + "/configs/hardware/quadratot-xl430.yaml"});
}

// The same with the hexapod: every process of the swap runs with TAUGAIT_ROBOT=hexapod (what
// --robot hexapod exports), so the simulator, the controller and the bridge (configs/robots/
// hexapod/hardware.yaml) all drive 18 joints; the emulator holds eighteen AX-12A, ids 1..18.
TEST_P(HotSwap, TheHexapodsBridgeTakesJointStateAndTheSimulatorTakesItBack) {
  const taugait::test::ScopedEnv robot("TAUGAIT_ROBOT", "hexapod");
  std::vector<std::string> ids{"--ids"};
  for (int id = 1; id <= 18; ++id) ids.push_back(std::to_string(id));
  hot_swap(std::string(GetParam()) == "loopback", ids, {}, 18);
}

INSTANTIATE_TEST_SUITE_P(Profiles, HotSwap, ::testing::Values("loopback", "loopback-udp"), [](const auto& profile) {
  return std::string(profile.param) == "loopback" ? "SharedMemory" : "Udp";
});
