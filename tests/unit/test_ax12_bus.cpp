// The AX-12A bus driver against the virtual bus, over a real pseudo-terminal: scan, reads of what
// the emulator holds, sync write moving all servos, a silent servo named while the others work,
// overload recovery, the error bits, status return level and broadcast silence.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <functional>

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <thread>

#include <taugait/hardware/ax12_bus.hpp>
#include <taugait/hardware/emulator.hpp>
#include <taugait/hardware/servo_robot.hpp>

#include "../support/waiting.hpp"

using namespace taugait::hardware;
namespace a = ax12_address;
using namespace std::chrono_literals;

using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

namespace {
const std::uint8_t kIds[] = {0, 1, 2, 3, 4, 5, 6, 7, 8};

struct Rig {
  Emulator emulator;
  SerialPort port{emulator.port()};
  Ax12Bus bus{port, std::chrono::milliseconds(100)};  // generous: the test machine may be loaded
};
}  // namespace

TEST(Ax12Bus, ScanFindsTheNineServos) {
  Rig rig;
  EXPECT_EQ(rig.bus.scan(std::span<const std::uint8_t>(kIds)),
            std::vector<std::uint8_t>(std::begin(kIds), std::end(kIds)));
  const std::uint8_t absent[] = {9, 42};
  EXPECT_TRUE(rig.bus.scan(absent).empty());
}

TEST(Ax12Bus, ReadsReturnWhatTheEmulatorHolds) {
  Rig rig;
  for (auto id : kIds) {
    const auto model = rig.bus.read(id, a::model_number, 2);
    ASSERT_TRUE(model) << int(id);
    EXPECT_EQ((*model)[0] | ((*model)[1] << 8), 12);  // AX-12
    const auto limits = rig.bus.read(id, a::cw_limit, 4);
    ASSERT_TRUE(limits);
    EXPECT_EQ((*limits)[2] | ((*limits)[3] << 8), 1023);
  }
  ASSERT_TRUE(rig.bus.write_word(3, a::goal_position, 700));
  EXPECT_EQ(rig.emulator.with_bus([](VirtualBus& b) { return b.servo(3)->word(a::goal_position); }), 700u);
}

TEST(Ax12Bus, SyncWriteMovesAllServos) {
  Rig rig;
  std::vector<protocol1::SyncEntry> torque, goals;
  for (auto id : kIds) {
    torque.push_back({id, {1}});
    const unsigned goal = 400 + 20 * id;
    goals.push_back({id, {static_cast<std::uint8_t>(goal & 0xFF), static_cast<std::uint8_t>(goal >> 8), 0, 0}});
  }
  rig.bus.sync_write(a::torque_enable, 1, torque);
  rig.bus.sync_write(a::goal_position, 4, goals);  // goal + moving speed 0 (full speed)
  // 112 units at 59 rpm take ~20 ms of the emulator's real time; a loaded machine takes longer.
  const auto at_goal = [&](std::uint8_t id) {
    const auto pos = rig.bus.read(id, a::present_position, 2);
    return pos && std::abs(((*pos)[0] | ((*pos)[1] << 8)) - (400 + 20 * id)) <= 1;
  };
  taugait::test::wait_for([&] { return std::all_of(std::begin(kIds), std::end(kIds), at_goal); }, 5000ms);
  for (auto id : kIds) {
    const auto pos = rig.bus.read(id, a::present_position, 2);
    ASSERT_TRUE(pos) << int(id);
    EXPECT_NEAR((*pos)[0] | ((*pos)[1] << 8), 400 + 20 * id, 1) << int(id);
  }
}

TEST(Ax12Bus, ASilentServoIsNamedAndTheOthersKeepWorking) {
  Rig rig;
  rig.emulator.with_bus([](VirtualBus& b) { return b.faults().silent.insert(4); });
  const auto found = rig.bus.scan(std::span<const std::uint8_t>(kIds));
  EXPECT_EQ(found, (std::vector<std::uint8_t>{0, 1, 2, 3, 5, 6, 7, 8}));
  EXPECT_EQ(rig.bus.counters().timeouts, 1u);
  EXPECT_TRUE(rig.bus.read(5, a::present_position, 2));  // the next servo is not disturbed
}

TEST(Ax12Bus, OverloadShutdownAndRecovery) {
  Rig rig;
  rig.emulator.with_bus([](VirtualBus& b) {
    b.servo(2)->overload();
    return 0;
  });

  protocol1::ErrorFlags e;
  const auto limit = rig.bus.read(2, a::torque_limit, 2, &e);
  ASSERT_TRUE(limit);
  EXPECT_TRUE(e.overload());
  EXPECT_EQ((*limit)[0] | ((*limit)[1] << 8), 0);               // the alarm zeroed Torque Limit; it still answers
  const auto w = rig.bus.write_word(2, a::torque_limit, 1023);  // recovery: rewrite Torque Limit
  ASSERT_TRUE(w);
  EXPECT_FALSE(rig.bus.read(2, a::torque_limit, 2, &e) && e.overload());
}

TEST(Ax12Bus, RangeInstructionAngleAndChecksumErrors) {
  Rig rig;
  auto w = rig.bus.write_word(1, a::goal_position, 2000);
  ASSERT_TRUE(w);
  EXPECT_TRUE(w->range());
  EXPECT_EQ(rig.emulator.with_bus([](VirtualBus& b) { return b.servo(1)->word(a::goal_position); }),
            512u);  // unchanged
  const std::uint8_t position[] = {0, 2};
  w = rig.bus.write(1, a::present_position, position);  // read-only
  ASSERT_TRUE(w);
  EXPECT_TRUE(w->range());
  auto s = rig.bus.transact(protocol1::instruction_packet(1, static_cast<protocol1::Instruction>(0x07)), 1);
  ASSERT_TRUE(s);
  EXPECT_TRUE(s->error.instruction());
  ASSERT_TRUE(rig.bus.write_word(1, a::cw_limit, 300));
  ASSERT_TRUE(rig.bus.write_word(1, a::ccw_limit, 700));
  w = rig.bus.write_word(1, a::goal_position, 800);
  ASSERT_TRUE(w);
  EXPECT_TRUE(w->angle_limit());
  protocol1::Bytes corrupt = protocol1::ping(6);
  corrupt.back() ^= 0x33;
  s = rig.bus.transact(corrupt, 6);
  ASSERT_TRUE(s);
  EXPECT_TRUE(s->error.checksum());
}

TEST(Ax12Bus, StatusReturnLevelAndBroadcastSilence) {
  Rig rig;
  const std::uint8_t level1[] = {1};
  // The new level already governs the reply to the write that sets it: level 1 answers no writes.
  EXPECT_FALSE(rig.bus.write(7, a::status_return_level, level1));
  const auto level = rig.bus.read(7, a::status_return_level, 1);
  ASSERT_TRUE(level);
  EXPECT_EQ((*level)[0], 1);
  EXPECT_FALSE(rig.bus.write_word(7, a::goal_position, 600));  // level 1: writes are not answered
  EXPECT_TRUE(rig.bus.read(7, a::goal_position, 2));           // reads still are
  EXPECT_FALSE(rig.bus.transact(protocol1::ping(protocol1::kBroadcastId), protocol1::kBroadcastId));
}

TEST(Ax12Bus, CorruptedRepliesAreRefused) {
  Rig rig;
  rig.emulator.with_bus([](VirtualBus& b) { return b.faults().corrupt_reply = 1.0; });
  EXPECT_FALSE(rig.bus.read(0, a::present_position, 2));
  EXPECT_GE(rig.bus.counters().bad_checksums, 1u);
  rig.emulator.with_bus([](VirtualBus& b) { return b.faults().corrupt_reply = 0.0; });
  EXPECT_TRUE(rig.bus.read(0, a::present_position, 2));
}

TEST(SerialPort, MissingPortIsNamed) {
  EXPECT_THAT([&] { SerialPort p("/dev/ttyNOPE"); },
              ThrowsMessage<SerialError>(HasSubstr("cannot open serial port '/dev/ttyNOPE'")));
}

TEST(SerialPort, OnePortOneOpenerAndADeafDeviceFailsTheWrite) {
  Emulator emulator;
  SerialPort first(emulator.port());
  EXPECT_THAT([&] { SerialPort second(emulator.port()); },
              ThrowsMessage<SerialError>(HasSubstr("is in use by another process")))
      << "a second opener";
  // The device stops reading: the pty's buffer fills, and a write fails in bounded time.
  emulator.stop_reading(true);
  const std::vector<std::uint8_t> packet(256, 0x55);
  const auto t0 = std::chrono::steady_clock::now();
  std::string error;
  for (int i = 0; i < 10000 && error.empty(); ++i) {
    try {
      first.write_all(packet);
    } catch (const SerialError& e) {
      error = e.what();
    }
  }
  EXPECT_NE(error.find("takes no data"), std::string::npos) << error;
  EXPECT_LT(std::chrono::steady_clock::now() - t0, 10s);
}

TEST(HardwareConfig, ANaNOrOutOfRangeCrouchPoseAndDuplicateIdsAreNamed) {
  const std::string file = std::string(TAUGAIT_SOURCE_DIR) + "/configs/hardware/quadratot.yaml";
  std::stringstream text;
  text << std::ifstream(file).rdbuf();
  const std::string good = text.str();
  EXPECT_NO_THROW(taugait::hardware::load_hardware_config(file));
  auto error_with = [&](const std::string& extra_yaml) {
    const std::string path = ::testing::TempDir() + "/hardware.yaml";
    YAML::Node n = YAML::Load(good);
    YAML::Node e = YAML::Load(extra_yaml);
    for (const auto& kv : e) n[kv.first.as<std::string>()] = kv.second;
    std::ofstream(path) << n;
    try {
      taugait::hardware::load_hardware_config(path);
    } catch (const std::exception& ex) {
      return std::string(ex.what());
    }
    return std::string("(accepted)");
  };
  EXPECT_NE(error_with("crouch: [0, 0, 0, .nan, 0, 0, 0, 0, 0]").find("crouch"), std::string::npos);
  EXPECT_NE(error_with("crouch: [0, 0, 0, 0, 0, 0, 0, 0, 5.0]").find("angle 8"), std::string::npos);
  EXPECT_NE(error_with("crouch: [0, 0, 0, 0, x, 0, 0, 0, 0]").find("not a number"), std::string::npos);
  EXPECT_NE(error_with("baud: 12345").find("12345 is not a rate the serial port can be set to"), std::string::npos);
  YAML::Node n = YAML::Load(good);
  n["joints"][3]["id"] = n["joints"][2]["id"].as<int>();
  const std::string path = ::testing::TempDir() + "/hardware-dup.yaml";
  std::ofstream(path) << n;
  EXPECT_THAT([&] { taugait::hardware::load_hardware_config(path); },
              ThrowsMessage<std::exception>(HasSubstr("is joint 2's too")))
      << "duplicate servo id accepted";
}

TEST(HardwareConfig, EachJointsServoModelIsReadAndOneBusRunsOneProtocol) {
  const std::string file = std::string(TAUGAIT_SOURCE_DIR) + "/configs/hardware/quadratot.yaml";
  const YAML::Node good = YAML::LoadFile(file);
  auto load_with = [&](const std::function<void(YAML::Node&)>& edit) {
    YAML::Node n = YAML::Clone(good);
    edit(n);
    const std::string path = ::testing::TempDir() + "/hardware-models.yaml";
    std::ofstream(path) << n;
    return taugait::hardware::load_hardware_config(path);
  };
  EXPECT_EQ(taugait::hardware::load_hardware_config(file).joints[4].model->name, "AX-12A");  // the shipped bus
  const HardwareConfig x = load_with([](YAML::Node& n) {
    for (auto j : n["joints"]) j["model"] = "XL430-W250";
    n["joints"][8]["model"] = "xm430";  // short forms are fine
    n["baud"] = 4000000;
  });
  EXPECT_EQ(x.protocol(), taugait::robot::DxlProtocol::v2);
  EXPECT_EQ(x.joints[8].model->name, "XM430-W350");
  EXPECT_EQ(x.baud, 4000000u);
  EXPECT_THAT([&] { load_with([](YAML::Node& n) { n["joints"][3]["model"] = "XL430-W250"; }); },
              ThrowsMessage<std::exception>(AllOf(HasSubstr("joints[3]"), HasSubstr("one bus runs one protocol"))))
      << "a bus of two protocols was accepted";
  EXPECT_THAT([&] { load_with([](YAML::Node& n) { n["joints"][0]["model"] = "MX-64"; }); },
              ThrowsMessage<std::exception>(HasSubstr("'MX-64' is not a servo model taugait knows")))
      << "an unknown model was accepted";
  // Saved and loaded back with its models.
  const std::string saved = ::testing::TempDir() + "/hardware-models-saved.yaml";
  taugait::hardware::save_hardware_config(x, saved);
  EXPECT_EQ(taugait::hardware::load_hardware_config(saved), x);
}

TEST(BusTiming, ASyncReadWaitsForEveryReplyInTurn) {
  BusTiming t;  // 1 Mbps
  t.return_delay_us = 0;
  // 9 servos x 32-byte replies after a 23-byte Sync Read: 10 us a byte.
  EXPECT_EQ(t.expected(23, 9, 32), std::chrono::microseconds(230 + 9 * 320));
  t.return_delay_us = 500;
  t.adapter_latency_ms = 16;  // once per transaction, not once per servo
  EXPECT_EQ(t.expected(23, 9, 32), std::chrono::microseconds(230 + 9 * 820 + 16000));
  EXPECT_EQ(t.expected(23, 1, 32), t.expected(23, 32));
}

TEST(BusTiming, TimeoutsFollowTheWireTheReturnDelayAndTheAdapter) {
  BusTiming t;  // 1 Mbps: 10 us a byte
  t.margin_ms = 2;
  // A READ of 8 bytes: 8 out, 14 back.
  EXPECT_EQ(t.expected(8, 14), std::chrono::microseconds(220));
  t.return_delay_us = 500;
  EXPECT_EQ(t.expected(8, 14), std::chrono::microseconds(720));
  t.return_delay_us = 0;
  t.adapter_latency_ms = 16;
  EXPECT_EQ(t.expected(8, 14), std::chrono::microseconds(16220));
  EXPECT_EQ(t.timeout(8, 14), std::chrono::microseconds(16220 + 2000 + 4000));
  t.baud = 57600;  // 173.6 us a byte
  t.adapter_latency_ms = 0;
  EXPECT_EQ(t.wire(14), std::chrono::microseconds(2431));
  // 40 Hz: 80 % of 25 ms after a 53-byte SYNC_WRITE (530 us).
  using us = std::chrono::microseconds;
  EXPECT_EQ(reads_per_cycle(us(25000), us(530), us(16220), 9), 1u);
  EXPECT_EQ(reads_per_cycle(us(25000), us(530), us(1220), 9), 9u);
  EXPECT_EQ(reads_per_cycle(us(25000), us(530), us(3000), 9), 6u);
  EXPECT_EQ(reads_per_cycle(us(5000), us(530), us(16220), 9), 1u);  // never none
}

TEST(HardwareConfig, SaveThenLoadGivesTheSameConfigAndTheOldTimeoutKeyIsExplained) {
  HardwareConfig c;
  c.port = "/dev/serial/by-id/usb-FTDI_FT232R-if00-port0";
  c.baud = 57600;
  c.adapter_latency_ms = 1.5;
  c.read_margin_ms = 3.25;
  c.cycle_rate = 50;
  c.command_timeout = 0.7;
  c.limp_after = 2;
  c.torque_limit = 900;
  c.compliance_margin = 2;
  c.compliance_slope = 64;
  for (std::size_t j = 0; j < 9; ++j)
    c.joints[j] = {static_cast<std::uint8_t>(20 + j), 0.01 * static_cast<double>(j) - 0.03, j % 2 ? -1 : 1,
                   taugait::robot::kServoModels[0], ""};
  c.leg_limit = 0.9;
  c.midline_limit = 0.3;
  c.crouch = {0.1, -0.1, 0.2, -0.2, 0.3, -0.3, 0.4, -0.4, 0.05};
  c.crouch_time = 1.5;
  c.startup_timeout = 2;
  c.missing_servo = MissingServo::refuse;
  c.ramp_time = 3;
  c.ramp_speed = 0.7;
  c.rejoin_after = 0.5;
  c.max_temperature = 60;
  c.min_voltage = 10;
  c.max_voltage = 12.2;
  c.overload_alarm_count = 4;
  c.overload_alarm_window = 20;
  const std::string path = ::testing::TempDir() + "/saved_hardware.yaml";
  save_hardware_config(c, path, "a test");
  EXPECT_EQ(load_hardware_config(path), c);
  c.adapter_latency_ms.reset();
  save_hardware_config(c, path);
  EXPECT_EQ(load_hardware_config(path), c);
  std::ofstream(path, std::ios::app) << "read_timeout_ms: 3\n";
  EXPECT_THAT([&] { load_hardware_config(path); },
              ThrowsMessage<std::exception>(AllOf(HasSubstr("read_timeout_ms"), HasSubstr("read_margin_ms"))));
}
