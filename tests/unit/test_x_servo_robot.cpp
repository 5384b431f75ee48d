// ServoRobot on an X-series bus (Protocol 2.0) against the emulator's XL430-W250 on a real
// pseudo-terminal: start-up sets position control mode with torque off and holds each servo where
// it is before torque goes on; EEPROM written only where it differs; every cycle reads all nine
// in one Sync Read; an overload is recovered by a Reboot and a new start, and repeated overloads,
// heat and a bad supply are alarms (torque off), with the supervisor crouching the others.
#include <gtest/gtest.h>

#include <taugait/hardware/bus_supervisor.hpp>
#include <taugait/hardware/emulator.hpp>
#include <taugait/hardware/servo_robot.hpp>

#include "../support/waiting.hpp"

using namespace taugait::hardware;
namespace robot = taugait::robot;
namespace flags = taugait::robot::flags;
namespace p2 = protocol2;
using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

namespace {

HardwareConfig x_config() {
  HardwareConfig c;
  c.startup_timeout = 0.2;
  c.baud = 57600;
  for (std::size_t j = 0; j < robot::kQuadratotJoints; ++j) {
    c.joints[j].id = static_cast<std::uint8_t>(j + 1);
    c.joints[j].model = &robot::servo_model("XL430-W250");
  }
  return c;
}

EmulatorOptions nine_xl430() {
  EmulatorOptions o;
  o.model = &robot::servo_model("XL430-W250");
  o.ids = {1, 2, 3, 4, 5, 6, 7, 8, 9};
  return o;
}

struct Rig {
  Emulator emulator{nine_xl430()};
  SerialPort port{emulator.port(), 57600};
  Protocol2Bus bus{port, 50ms};  // generous: the test machine may be loaded
  template <class Fn>
  auto servo(std::uint8_t id, Fn&& fn) {
    return emulator.with_x_bus([&](VirtualXBus& b) { return fn(*b.servo(id)); });
  }
  std::int64_t reg(std::uint8_t id, std::uint16_t address, std::uint8_t size) {
    return servo(id, [&](VirtualXServo& s) { return s.value(address, size); });
  }
};

struct FakeClock {
  Clock::time_point t = Clock::now();
  ServoRobot::Now now() {
    return [this] { return t; };
  }
};

}  // namespace

TEST(XStartUp, PositionModeIsSetWithTorqueOffAndEachServoIsHeldWhereItIsBeforeTorqueOn) {
  Rig rig;
  // Servo 5 was left in velocity mode with torque on by another program, at 1500 counts.
  rig.servo(5, [](VirtualXServo& s) {
    s.place(1500, 1500);
    const std::uint8_t velocity_mode[] = {1}, on[] = {1};
    s.write(11, velocity_mode);
    s.write(64, on);
    return 0;
  });
  ServoRobot robot(rig.bus, x_config());
  const StartReport report = robot.start();
  EXPECT_TRUE(report.missing.empty());
  EXPECT_EQ(rig.reg(5, 11, 1), 3);      // position control
  EXPECT_EQ(rig.reg(5, 64, 1), 1);      // torque on again, at the end
  EXPECT_EQ(rig.reg(5, 116, 4), 1500);  // goal = where it was
  EXPECT_EQ(rig.reg(5, 9, 1), 0);       // return delay
  // The legs' limits: +-60 deg around 2048 = 2048 -+ 683 counts.
  EXPECT_EQ(rig.reg(1, 52, 4), 2048 - 683);
  EXPECT_EQ(rig.reg(1, 48, 4), 2048 + 683);
  bool mode_noted = false;
  for (const auto& n : report.notes) mode_noted |= n.find("servo 5): operating mode 1 -> 3") != std::string::npos;
  EXPECT_TRUE(mode_noted);
  // Return delay (1), operating mode on servo 5 only (1), limits (8) per servo.
  EXPECT_EQ(report.eeprom_bytes, 9u * 9u + 1u);
  EXPECT_GT(rig.reg(5, 112, 4), 0);  // the first moves at the ramp speed (Profile Velocity)
  ServoRobot again(rig.bus, x_config());
  EXPECT_EQ(again.start().eeprom_bytes, 0u);  // a second start writes none
}

TEST(XRunning, OneSyncReadPerCycleReadsEveryServoAndGoalsMoveThem) {
  Rig rig;
  ServoRobot robot(rig.bus, x_config());
  ASSERT_TRUE(robot.start().missing.empty());
  robot::JointTargets t = robot::zero_targets(robot::kQuadratotJoints);
  t.position[2] = 0.5;
  const std::size_t before = rig.bus.counters().transactions;
  robot.write(t);
  robot.read();
  EXPECT_EQ(rig.bus.counters().transactions - before, 1u);  // nine servos, one transaction
  EXPECT_EQ(robot.reads_per_cycle(), robot::kQuadratotJoints);
  robot::RobotState s = robot::sized_state(robot::kQuadratotJoints);
  for (int i = 0; i < 400 && std::fabs(s.position[2] - 0.5) > 0.0016; ++i) {  // 1 rad/s ramp: 0.5 s
    robot.write(t);
    s = robot.read();
    std::this_thread::sleep_for(5ms);
  }
  EXPECT_NEAR(s.position[2], 0.5, 2 * 3.14159265358979 / 4096);
  for (std::size_t j = 0; j < robot::kQuadratotJoints; ++j) {
    EXPECT_EQ(s.error_flags[j] & (flags::no_response | flags::not_started), 0) << j;
    EXPECT_DOUBLE_EQ(s.voltage[j], 12.0);
  }
  // A silent servo: flagged, the others still read in the same Sync Read.
  rig.emulator.with_x_bus([](VirtualXBus& b) { return b.faults().silent.insert(7); });
  s = robot.read();
  EXPECT_TRUE(s.error_flags[6] & flags::no_response);
  EXPECT_FALSE(s.error_flags[5] & flags::no_response);
}

TEST(XRunning, AnOverloadIsRecoveredByARebootAndRepeatedOnesAreAnAlarm) {
  Rig rig;
  FakeClock clock;
  HardwareConfig c = x_config();
  c.overload_alarm_count = 2;
  ServoRobot robot(rig.bus, c, clock.now());
  ASSERT_TRUE(robot.start().missing.empty());
  rig.servo(3, [](VirtualXServo& s) {
    s.overload();
    return 0;
  });
  EXPECT_EQ(rig.reg(3, 64, 1), 0);  // the servo's own shutdown
  robot.read();                     // sees the alert, reads Hardware Error Status, reboots it
  EXPECT_EQ(robot.recoveries(), 1u);
  EXPECT_EQ(rig.reg(3, 70, 1), 0);  // cleared
  robot.read();                     // started again: goal = where it is, torque on
  EXPECT_EQ(robot.phase(2), ServoPhase::running);
  EXPECT_EQ(rig.reg(3, 64, 1), 1);
  EXPECT_TRUE(robot.alarms().empty());
  clock.t += 2s;
  rig.servo(3, [](VirtualXServo& s) {
    s.overload();
    return 0;
  });
  robot.read();
  ASSERT_EQ(robot.alarms().size(), 1u);
  EXPECT_EQ(robot.alarms()[0].joint, 2u);
  EXPECT_EQ(robot.alarms()[0].flag, flags::overload);
  EXPECT_EQ(robot.phase(2), ServoPhase::alarm);
}

TEST(XRunning, HeatIsAnAlarmAndTheSupervisorCrouchesTheOthers) {
  Rig rig;
  FakeClock clock;
  ServoRobot robot(rig.bus, x_config(), clock.now());
  ASSERT_TRUE(robot.start().missing.empty());
  BusSupervisor sup(robot, clock.t);
  robot::JointTargets t = robot::zero_targets(robot::kQuadratotJoints);
  sup.cycle(clock.t, t, clock.t);
  rig.servo(8, [](VirtualXServo& s) {
    s.set_temperature(80);  // above the servo's own 72 deg C limit: it latches overheating and lets go
    return 0;
  });
  // The emulator's dynamics step latches it (hardware error status, register 70), in real time.
  ASSERT_TRUE(taugait::test::wait_for([&] { return (rig.reg(8, 70, 1) & x_error::overheating) != 0; }, 5000ms));
  clock.t += 25ms;
  const auto s = sup.cycle(clock.t, t, clock.t);
  ASSERT_EQ(sup.mode(), BusSupervisor::Mode::alarm);
  EXPECT_TRUE(s.error_flags[7] & flags::overheat);
  EXPECT_TRUE(s.error_flags[7] & flags::torque_off);
  EXPECT_TRUE(s.error_flags[0] & flags::safety_hold);
  EXPECT_EQ(rig.reg(8, 64, 1), 0);
  // Shutdown: the others crouch, then everything is limp.
  sup.crouch_and_stop(s.position, [](std::chrono::microseconds) {});
  rig.bus.ping(1);  // a transaction after the broadcasts: the emulator has handled them
  for (std::uint8_t id = 1; id <= 9; ++id) EXPECT_EQ(rig.reg(id, 64, 1), 0) << int(id);
}
