// `taugait bridge` on the virtual bus (held in this process, so the servos can be inspected):
// commands from another participant move the servos; a silent servo is reported by id while the
// others go on; an overloaded servo is recovered; SIGTERM crouches, then turns torque off.
#include <gtest/gtest.h>

#include <cmath>
#include <csignal>
#include <filesystem>
#include <thread>

#include <taugait/dds/endpoint.hpp>
#include <taugait/dds/participant.hpp>
#include <taugait/hardware/emulator.hpp>
#include <taugait/robot/ax12_units.hpp>

#include "process.hpp"

namespace msg = taugait::msg;
namespace tdds = taugait::dds;
namespace hw = taugait::hardware;
namespace a = taugait::hardware::ax12_address;
using taugait::test::Process;
using namespace std::chrono_literals;

TEST(Bridge, DrivesTheServosReportsFaultsAndShutsDownSafely) {
  hw::Emulator emulator;
  Process bridge({taugait::test::taugait_bin(), "bridge", "--port", emulator.port()});
  tdds::Participant p(tdds::options_from_environment());
  tdds::Writer<msg::JointCommand> commands(p, msg::kJointCommandTopic);
  tdds::Reader<msg::JointState> states(p, msg::kJointStateTopic);
  ASSERT_TRUE(commands.wait_for_readers(1, 20s) && states.wait_for_writers(1, 20s)) << bridge.err();

  // Command hip 0 to 0.3 rad and knee 1 beyond its limit, for a second at 50 Hz.
  msg::JointCommand c;
  c.position()[0] = 0.3;
  c.position()[1] = 2.0;
  for (int i = 0; i < 50; ++i) {
    c.seq(static_cast<std::uint64_t>(i + 1));
    commands.write(c);
    std::this_thread::sleep_for(20ms);
  }
  const auto goal = [&](std::uint8_t id) {
    return emulator.with_bus([&](hw::VirtualBus& b) { return b.servo(id)->word(a::goal_position); });
  };
  EXPECT_EQ(goal(0), static_cast<unsigned>(taugait::robot::ax12::position_units(0.3)));
  EXPECT_EQ(goal(1),
            static_cast<unsigned>(taugait::robot::ax12::position_units(1.0471975511965976)));  // clamped to +60 deg
  msg::JointState s;
  bool got = false;
  for (int i = 0; i < 100 && !got; ++i) {
    while (states.take(s)) got = true;
    std::this_thread::sleep_for(5ms);
  }
  ASSERT_TRUE(got);
  EXPECT_EQ(s.source(), "bridge");
  EXPECT_NEAR(s.position()[0], 0.3, 0.01);  // the servo got there and reports it
  EXPECT_TRUE(s.error_flags()[1] & msg::JOINT_FLAG_COMMAND_CLAMPED);

  // Servo 4 falls silent: it is reported by id, the others keep being read.
  emulator.with_bus([](hw::VirtualBus& b) { return b.faults().silent.insert(4); });
  std::this_thread::sleep_for(300ms);
  while (states.take(s)) {
  }
  std::this_thread::sleep_for(50ms);
  ASSERT_TRUE(states.take(s) || (std::this_thread::sleep_for(50ms), states.take(s)));
  EXPECT_TRUE(s.error_flags()[4] & msg::JOINT_FLAG_NO_RESPONSE);
  EXPECT_FALSE(s.error_flags()[3] & msg::JOINT_FLAG_NO_RESPONSE);
  emulator.with_bus([](hw::VirtualBus& b) { return b.faults().silent.erase(4); });

  // Servo 2 overloads: the alarm zeroes Torque Limit; the bridge writes it back.
  emulator.with_bus([](hw::VirtualBus& b) {
    b.servo(2)->overload();
    return 0;
  });
  std::this_thread::sleep_for(500ms);
  EXPECT_EQ(emulator.with_bus([](hw::VirtualBus& b) { return b.servo(2)->word(a::torque_limit); }), 1023u);

  // SIGTERM: crouch, then torque off.
  bridge.signal(SIGTERM);
  ASSERT_EQ(bridge.wait(10s).value_or(-1), 0) << bridge.err();
  EXPECT_NE(bridge.err().find("crouched, torque off"), std::string::npos) << bridge.err();
  for (std::uint8_t id = 0; id < 9; ++id) {
    EXPECT_EQ(emulator.with_bus([&](hw::VirtualBus& b) { return b.servo(id)->read(a::torque_enable, 1)->front(); }), 0)
        << int(id);
  }
  EXPECT_EQ(goal(0), static_cast<unsigned>(taugait::robot::ax12::position_units(0.5)));  // the crouch pose
}

TEST(Bridge, ReconnectsWhenItsPortVanishesAndReturns) {
  // The bridge opens a stable path (a symlink, as udev gives a USB adapter); the virtual bus
  // behind it goes away and a new one appears under the same path.
  const std::string link = ::testing::TempDir() + "/ttyQuadratot";
  std::filesystem::remove(link);
  auto first = std::make_unique<hw::Emulator>();
  std::filesystem::create_symlink(first->port(), link);
  Process bridge({taugait::test::taugait_bin(), "bridge", "--port", link});
  tdds::Participant p(tdds::options_from_environment());
  tdds::Reader<msg::JointState> states(p, msg::kJointStateTopic);
  ASSERT_TRUE(states.wait_for_writers(1, 20s)) << bridge.err();
  first.reset();  // the port vanishes
  for (int i = 0; i < 200 && bridge.err().find("serial port lost") == std::string::npos; ++i)
    std::this_thread::sleep_for(10ms);
  EXPECT_NE(bridge.err().find("serial port lost"), std::string::npos) << bridge.err();
  hw::Emulator second;
  std::filesystem::remove(link);
  std::filesystem::create_symlink(second.port(), link);
  // States flow again once the bridge has reopened the port.
  msg::JointState s;
  while (states.take(s)) {
  }
  bool again = false;
  for (int i = 0; i < 400 && !again; ++i) {
    std::this_thread::sleep_for(10ms);
    again = states.take(s);
  }
  EXPECT_TRUE(again) << bridge.err();
  EXPECT_GT(second.with_bus([](hw::VirtualBus& b) { return b.packets_handled(); }), 9u);  // it configured the new bus
}

TEST(Bridge, ADeviceThatStopsReadingHandsJointStateBackAndStillStops) {
  hw::Emulator emulator;
  Process bridge({taugait::test::taugait_bin(), "bridge", "--port", emulator.port()});
  tdds::Participant p(tdds::options_from_environment());
  tdds::Reader<msg::JointState> states(p, msg::kJointStateTopic);
  ASSERT_TRUE(states.wait_for_writers(1, 20s)) << bridge.err();
  // A second bridge on the same port is refused, naming it.
  Process second({taugait::test::taugait_bin(), "bridge", "--port", emulator.port()});
  EXPECT_EQ(second.wait(20s).value_or(-1), 1);
  EXPECT_NE(second.err().find("is in use by another process"), std::string::npos) << second.err();

  emulator.stop_reading(true);
  auto noticed = [&] {
    return bridge.err().find("takes no data") != std::string::npos ||
           bridge.err().find("no servo answers") != std::string::npos;
  };
  for (int i = 0; i < 3000 && !noticed(); ++i) std::this_thread::sleep_for(10ms);
  ASSERT_TRUE(noticed()) << bridge.err();
  // No states while the robot is unreachable: the topic is free for the simulator.
  msg::JointState s;
  std::this_thread::sleep_for(200ms);
  while (states.take(s)) {
  }
  std::this_thread::sleep_for(500ms);
  EXPECT_FALSE(states.take(s)) << "joint_state still published from a bus that takes no data";
  // SIGINT still ends it, saying what it could not do.
  bridge.signal(SIGINT);
  const auto status = bridge.wait(15s);
  ASSERT_TRUE(status.has_value()) << "the bridge hangs on a deaf device\n" << bridge.err();
  EXPECT_NE(bridge.err().find("neither crouched nor switched off"), std::string::npos) << bridge.err();
}
