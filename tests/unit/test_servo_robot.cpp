// ServoRobot's start-up and alarms against the virtual bus on a real pseudo-terminal: a servo that
// misses its first reads is never sent a goal but its own position; EEPROM is only written where
// it differs; a servo outside its limits is reported and brought back at the ramp speed; the
// supervisor's watchdog, limp, alarm (limp one, crouch the others) and unreachable-bus paths, on
// a fake clock.
#include <gtest/gtest.h>

#include <thread>

#include <taugait/hardware/bus_supervisor.hpp>
#include <taugait/hardware/emulator.hpp>
#include <taugait/hardware/servo_robot.hpp>
#include <taugait/robot/ax12_units.hpp>

#include "../support/waiting.hpp"

using namespace taugait::hardware;
namespace robot = taugait::robot;
namespace flags = taugait::robot::flags;
namespace a = ax12_address;
using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

namespace {

struct Rig {
  Emulator emulator;
  SerialPort port{emulator.port()};
  Ax12Bus bus{port, 50ms};  // generous: the test machine may be loaded
  template <class Fn>
  auto servo(std::uint8_t id, Fn&& fn) {
    return emulator.with_bus([&](VirtualBus& b) { return fn(*b.servo(id)); });
  }
};

// A clock the test moves; the emulator still runs in real time underneath.
struct FakeClock {
  Clock::time_point t = Clock::now();
  ServoRobot::Now now() {
    return [this] { return t; };
  }
};

HardwareConfig quick_config() {
  HardwareConfig c;
  c.startup_timeout = 0.2;
  return c;
}

const unsigned kRampUnits = static_cast<unsigned>(robot::ax12::speed_units(1.0));

}  // namespace

TEST(StartUp, AServoThatMissesItsFirstReadsIsGivenNoGoalButItsOwnPosition) {
  Rig rig;
  // Servo 4 sits at 700 with torque off and a stale goal of 300 in RAM from an earlier program;
  // its replies are lost (it still hears broadcasts, as a servo with a bad return line would).
  rig.servo(4, [](VirtualServo& s) {
    s.place(700, 300);
    return 0;
  });
  rig.emulator.with_bus([](VirtualBus& b) { return b.faults().silent.insert(4); });
  ServoRobot robot(rig.bus, quick_config());
  const StartReport report = robot.start();
  EXPECT_EQ(report.missing, std::vector<std::size_t>{4});
  EXPECT_EQ(robot.phase(4), ServoPhase::not_started);
  robot::JointTargets zero =
      robot::zero_targets(robot::kQuadratotJoints);  // every joint commanded to 0 rad = 512 units
  for (int i = 0; i < 10; ++i) {
    robot.write(zero);
    const auto s = robot.read();
    EXPECT_TRUE(s.error_flags[4] & flags::not_started);
    EXPECT_TRUE(s.error_flags[4] & flags::no_response);
  }
  EXPECT_TRUE(rig.servo(4, [](VirtualServo& s) { return s.goal_writes(); }).empty());
  EXPECT_EQ(rig.servo(4, [](VirtualServo& s) { return s.read(a::torque_enable, 1)->front(); }), 0);
  EXPECT_NEAR(rig.servo(4, [](VirtualServo& s) { return s.position_units(); }), 700, 0.5);  // never moved

  // It answers: it is started like the others, goal = where it is, before torque goes on.
  rig.emulator.with_bus([](VirtualBus& b) { return b.faults().silent.erase(4); });
  for (int i = 0; i < 3 && robot.phase(4) != ServoPhase::running; ++i) robot.read();
  ASSERT_EQ(robot.phase(4), ServoPhase::running);
  robot.write(zero);
  robot.read();  // a transaction after the broadcast: the emulator has handled both
  const auto goals = rig.servo(4, [](VirtualServo& s) { return s.goal_writes(); });
  ASSERT_GE(goals.size(), 2u);
  EXPECT_EQ(goals[0].goal, 700u);
  EXPECT_EQ(goals[0].speed, kRampUnits);
  EXPECT_FALSE(goals[0].torque);   // the goal was set while torque was still off
  EXPECT_EQ(goals[1].goal, 512u);  // then the command, at the ramp speed
  EXPECT_EQ(goals[1].speed, kRampUnits);
  EXPECT_TRUE(goals[1].torque);
  const auto events = robot.take_events();
  ASSERT_FALSE(events.empty());
  EXPECT_NE(events.back().find("joint 4 (lower_right_hip, servo 4) answers: started"), std::string::npos)
      << events.back();
  // The others were also started where they stood, torque still off at their first goal.
  const std::uint8_t others[] = {0, 3, 8};
  for (std::uint8_t id : others) {
    const auto g = rig.servo(id, [](VirtualServo& s) { return s.goal_writes(); });
    ASSERT_FALSE(g.empty());
    EXPECT_EQ(g[0].goal, 512u);
    EXPECT_FALSE(g[0].torque);
  }
}

TEST(StartUp, EepromIsWrittenOnlyWhereItDiffers) {
  Rig rig;
  auto eeprom = [&] {
    std::size_t n = 0;
    for (std::uint8_t id = 0; id < 9; ++id)
      n += rig.servo(id, [](VirtualServo& s) { return s.eeprom_bytes_written(); });
    return n;
  };
  {
    ServoRobot first(rig.bus, quick_config());
    const auto r = first.start();
    EXPECT_EQ(r.eeprom_bytes, 9u * 5u);  // return delay (1) and both angle limits (4), per servo
    EXPECT_EQ(eeprom(), 9u * 5u);
  }
  ServoRobot second(rig.bus, quick_config());
  const auto r = second.start();
  EXPECT_EQ(r.eeprom_bytes, 0u);
  EXPECT_EQ(eeprom(), 9u * 5u);  // a second start writes none
  // One changed limit: only that servo's limits are written again.
  HardwareConfig narrower = quick_config();
  narrower.midline_limit = 0.3;
  ServoRobot third(rig.bus, narrower);
  EXPECT_EQ(third.start().eeprom_bytes, 4u);
}

TEST(StartUp, AServoOutsideItsLimitsIsReportedAndBroughtBackAtTheRampSpeed) {
  Rig rig;
  rig.servo(2, [](VirtualServo& s) {
    s.place(100, 100);  // -120 deg; the leg limit is -60 deg = 307 units
    return 0;
  });
  ServoRobot robot(rig.bus, quick_config());
  const auto report = robot.start();
  EXPECT_TRUE(report.missing.empty());
  ASSERT_EQ(report.notes.size(), 9u * 2u + 1u);  // 9 x (return delay, limits) + this one
  bool named = false;
  for (const auto& n : report.notes) named |= n.find("joint 2 (lower_left_hip, servo 2) is at -120.") == 0;
  EXPECT_TRUE(named);
  const auto g = rig.servo(2, [](VirtualServo& s) { return s.goal_writes(); });
  ASSERT_FALSE(g.empty());
  EXPECT_EQ(g[0].goal, 307u);
  EXPECT_EQ(g[0].speed, kRampUnits);
}

TEST(Supervisor, WatchdogHoldsThenLimpsAndCommandsBringTheServosBackSafely) {
  Rig rig;
  FakeClock clock;
  HardwareConfig c = quick_config();
  c.limp_after = 1.0;
  ServoRobot robot(rig.bus, c, clock.now());
  ASSERT_TRUE(robot.start().missing.empty());
  BusSupervisor sup(robot, clock.t);
  robot::JointTargets cmd = robot::zero_targets(robot::kQuadratotJoints);
  cmd.position[0] = 0.2;
  auto commanded_at = clock.t;
  sup.cycle(clock.t, cmd, commanded_at);
  EXPECT_EQ(sup.mode(), BusSupervisor::Mode::following);
  clock.t += 600ms;
  sup.cycle(clock.t, cmd, commanded_at);
  EXPECT_EQ(sup.mode(), BusSupervisor::Mode::holding);
  clock.t += 1000ms;
  const auto s = sup.cycle(clock.t, cmd, commanded_at);
  EXPECT_EQ(sup.mode(), BusSupervisor::Mode::limp);
  EXPECT_TRUE(s.error_flags[0] & flags::torque_off);
  EXPECT_EQ(rig.servo(0, [](VirtualServo& v) { return v.read(a::torque_enable, 1)->front(); }), 0);
  const std::size_t goals_before = rig.servo(0, [](VirtualServo& v) { return v.goal_writes().size(); });
  clock.t += 25ms;
  sup.cycle(clock.t, cmd, commanded_at);
  EXPECT_EQ(rig.servo(0, [](VirtualServo& v) { return v.goal_writes().size(); }), goals_before);  // limp: no goals
  // Commands are back: the servos are started again (goal = where they are, then torque).
  commanded_at = clock.t;
  sup.cycle(clock.t, cmd, commanded_at);
  EXPECT_EQ(sup.mode(), BusSupervisor::Mode::following);
  EXPECT_EQ(robot.phase(0), ServoPhase::running);
  const auto g = rig.servo(0, [](VirtualServo& v) { return v.goal_writes(); });
  ASSERT_GT(g.size(), goals_before);
  EXPECT_FALSE(g[goals_before].torque);
  EXPECT_EQ(rig.servo(0, [](VirtualServo& v) { return v.read(a::torque_enable, 1)->front(); }), 1);
}

TEST(Supervisor, AnOverheatingServoGoesLimpAndTheOthersCrouchAndIgnoreCommands) {
  Rig rig;
  FakeClock clock;
  HardwareConfig c = quick_config();
  c.crouch = {0.5, -0.5, 0.5, -0.5, 0.5, -0.5, 0.5, -0.5, 0.0};
  c.crouch_time = 1.0;
  ServoRobot robot(rig.bus, c, clock.now());
  ASSERT_TRUE(robot.start().missing.empty());
  BusSupervisor sup(robot, clock.t);
  robot::JointTargets cmd = robot::zero_targets(robot::kQuadratotJoints);
  sup.cycle(clock.t, cmd, clock.t);
  rig.servo(5, [](VirtualServo& s) {
    s.set_temperature(68);  // above max_temperature 65, below the servo's own 70
    return 0;
  });
  // The emulator's dynamics step publishes it in the control table, in real time.
  ASSERT_TRUE(taugait::test::wait_for(
      [&] { return rig.servo(5, [](VirtualServo& v) { return v.read(a::present_temperature, 1)->front(); }) == 68; },
      5000ms));
  clock.t += 25ms;
  auto s = sup.cycle(clock.t, cmd, clock.t);
  EXPECT_EQ(sup.mode(), BusSupervisor::Mode::alarm);
  ASSERT_EQ(robot.alarms().size(), 1u);
  EXPECT_EQ(robot.alarms()[0].joint, 5u);
  EXPECT_EQ(robot.alarms()[0].flag, flags::overheat);
  EXPECT_EQ(rig.servo(5, [](VirtualServo& v) { return v.read(a::torque_enable, 1)->front(); }), 0);
  bool said = false;
  for (const auto& e : sup.take_events())
    said |= e.text.find("alarm: joint 5 (lower_right_knee, servo 5) at 68 deg C") == 0;
  EXPECT_TRUE(said);
  // Crouch over crouch_time; commands are ignored; the state says why, per servo.
  cmd.position[0] = -0.8;
  for (int i = 0; i < 50; ++i) {
    clock.t += 25ms;
    s = sup.cycle(clock.t, cmd, clock.t);
  }
  // A sync write has no reply: the emulator may still be reading the last one.
  const unsigned crouch0 = static_cast<unsigned>(robot.units_of(0, 0.5));
  const auto goal0 = [&] { return rig.servo(0, [](VirtualServo& v) { return v.word(a::goal_position); }); };
  taugait::test::wait_for([&] { return goal0() == crouch0; }, 5000ms);
  EXPECT_EQ(goal0(), crouch0);
  EXPECT_TRUE(s.error_flags[5] & flags::overheat);
  EXPECT_TRUE(s.error_flags[5] & flags::torque_off);
  EXPECT_TRUE(s.error_flags[0] & flags::safety_hold);
  EXPECT_FALSE(s.error_flags[5] & flags::safety_hold);
}

TEST(Supervisor, RepeatedOverloadsAreAnAlarmASingleOneIsRecovered) {
  Rig rig;
  FakeClock clock;
  ServoRobot robot(rig.bus, quick_config(), clock.now());
  ASSERT_TRUE(robot.start().missing.empty());
  BusSupervisor sup(robot, clock.t);
  robot::JointTargets cmd = robot::zero_targets(robot::kQuadratotJoints);
  for (int k = 0; k < 3; ++k) {
    rig.servo(2, [](VirtualServo& s) {
      s.overload();
      return 0;
    });
    clock.t += 1500ms;  // more than the one-second recovery spacing, inside the 10 s window
    sup.cycle(clock.t, cmd, clock.t);
    if (k < 2) {
      EXPECT_EQ(sup.mode(), BusSupervisor::Mode::following) << k;
      EXPECT_EQ(robot.recoveries(), static_cast<std::size_t>(k + 1));
      EXPECT_EQ(rig.servo(2, [](VirtualServo& s) { return s.word(a::torque_limit); }), 1023u);
    }
  }
  EXPECT_EQ(sup.mode(), BusSupervisor::Mode::alarm);
  ASSERT_EQ(robot.alarms().size(), 1u);
  EXPECT_EQ(robot.alarms()[0].flag, flags::overload);
}

TEST(Supervisor, ALowSupplyIsAnAlarm) {
  Rig rig;
  FakeClock clock;
  ServoRobot robot(rig.bus, quick_config(), clock.now());
  ASSERT_TRUE(robot.start().missing.empty());
  BusSupervisor sup(robot, clock.t);
  rig.servo(7, [](VirtualServo& s) {
    s.set_voltage(8.4);
    return 0;
  });
  clock.t += 25ms;
  const auto s = sup.cycle(clock.t, robot::zero_targets(robot::kQuadratotJoints), clock.t);
  ASSERT_EQ(robot.alarms().size(), 1u);
  EXPECT_EQ(robot.alarms()[0].joint, 7u);
  EXPECT_NE(robot.alarms()[0].why.find("supply 8.4 V"), std::string::npos) << robot.alarms()[0].why;
  EXPECT_NEAR(s.voltage[7], 8.4, 1e-9);
  EXPECT_NEAR(s.voltage[6], 12.0, 1e-9);
}

TEST(Supervisor, ABusOnWhichNobodyAnswersIsUnreachableAfterAQuarterSecond) {
  Rig rig;
  FakeClock clock;
  ServoRobot robot(rig.bus, quick_config(), clock.now());
  ASSERT_TRUE(robot.start().missing.empty());
  BusSupervisor sup(robot, clock.t);
  rig.emulator.with_bus([](VirtualBus& b) {
    for (std::uint8_t id = 0; id < 9; ++id) b.faults().silent.insert(id);
    return 0;
  });
  clock.t += 200ms;
  EXPECT_NO_THROW(sup.cycle(clock.t, robot::zero_targets(robot::kQuadratotJoints), clock.t));
  clock.t += 100ms;
  EXPECT_THROW(sup.cycle(clock.t, robot::zero_targets(robot::kQuadratotJoints), clock.t), SerialError);
}

TEST(Supervisor, ASlowAdapterMeansFewerReadsPerCycleNotSilentServos) {
  // 16 ms of emulated adapter latency (an untuned FTDI chip), timeouts planned for it.
  Emulator emulator({0, 1, 2, 3, 4, 5, 6, 7, 8}, 16ms);
  SerialPort port(emulator.port());
  BusTiming timing;
  timing.adapter_latency_ms = 16;
  timing.margin_ms = 6;  // a loaded test machine
  Ax12Bus bus(port, timing);
  ServoRobot robot(bus, quick_config());
  ASSERT_TRUE(robot.start().missing.empty());
  BusSupervisor sup(robot, Clock::now());
  robot::JointTargets cmd = robot::zero_targets(robot::kQuadratotJoints);
  robot::RobotState s = robot::sized_state(robot::kQuadratotJoints);
  for (int i = 0; i < 18; ++i) s = sup.cycle(Clock::now(), cmd, Clock::now());
  EXPECT_EQ(robot.reads_per_cycle(), 1u);  // one 16 ms READ fits in 80 % of a 25 ms cycle
  for (std::size_t j = 0; j < 9; ++j) EXPECT_FALSE(s.error_flags[j] & flags::no_response) << j;
  bool said = false;
  for (const auto& e : sup.take_events())
    said |= e.text.find("1 of 9 servos are read per 25 ms cycle") != std::string::npos;
  EXPECT_TRUE(said);
}
