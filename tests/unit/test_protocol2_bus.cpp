// The Protocol 2.0 master and the bus tools against X-series servos behind the emulator's
// pseudo-terminal: ping, read and write with error codes, one Sync Read for 18 servos with a
// silent one's gap, Sync Write of goals, scan in both protocols (and auto), renumbering, a baud
// change to 2 Mbps, live readings and calibration; and the emulator's wire time.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <taugait/hardware/bus_tools.hpp>
#include <taugait/hardware/emulator.hpp>
#include <taugait/hardware/protocol2_bus.hpp>

using namespace taugait;
using namespace taugait::hardware;
namespace p2 = protocol2;
using namespace std::chrono_literals;

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

namespace {
std::vector<std::uint8_t> ids_upto(int n) {
  std::vector<std::uint8_t> ids;
  for (int i = 1; i <= n; ++i) ids.push_back(static_cast<std::uint8_t>(i));
  return ids;
}
EmulatorOptions x_bus(std::vector<std::uint8_t> ids, const char* model = "XL430-W250") {
  EmulatorOptions o;
  o.model = &robot::servo_model(model);
  o.ids = std::move(ids);
  return o;
}
// Generous on a loaded test machine; a timeout here means "no answer", not "slow".
constexpr auto kTimeout = 250ms;  // 50 ms once missed an answer with both cores busy
}  // namespace

TEST(Protocol2Bus, PingReadAndWriteAnX430OnThePty) {
  Emulator emulator(x_bus({1, 2}, "XM430-W350"));
  SerialPort port(emulator.port(), 57600);  // the X series' factory rate
  Protocol2Bus bus(port, kTimeout);
  const auto ping = bus.ping(2);
  ASSERT_TRUE(ping);
  EXPECT_EQ(ping->model_number, 1020);
  EXPECT_FALSE(bus.ping(7));
  EXPECT_EQ(bus.counters().timeouts, 1u);
  const auto error = bus.write_value(1, 116, 4, 5000);  // beyond 4095
  ASSERT_TRUE(error);
  EXPECT_EQ(error->code(), 4);
  p2::StatusError e;
  EXPECT_FALSE(bus.read(1, 300, 4, &e));
  EXPECT_EQ(e.code(), 7);
  ASSERT_TRUE(bus.write_value(1, 116, 4, 2100));
  const auto goal = bus.read(1, 116, 4);
  ASSERT_TRUE(goal);
  EXPECT_EQ(p2::little_endian_value(*goal), 2100);
}

TEST(Protocol2Bus, OneSyncReadReadsEighteenServosAndASilentOneIsMissingOnly) {
  const auto ids = ids_upto(18);
  Emulator emulator(x_bus(ids));
  emulator.with_x_bus([](VirtualXBus& b) {
    b.servo(5)->place(1500, 1500);
    return 0;
  });
  SerialPort port(emulator.port(), 57600);
  Protocol2Bus bus(port, kTimeout);
  // Present Load .. Present Temperature: 21 bytes, everything the bridge needs, in one transaction.
  auto r = bus.sync_read(126, 21, ids);
  ASSERT_EQ(r.size(), 18u);
  for (const auto& s : r) ASSERT_TRUE(s.data) << "servo " << int(s.id);
  EXPECT_EQ(p2::little_endian_value(std::span(*r[4].data).subspan(132 - 126, 4)), 1500);
  EXPECT_EQ((*r[0].data)[146 - 126], 32);  // temperature
  EXPECT_EQ(bus.counters().transactions, 1u);
  emulator.with_x_bus([](VirtualXBus& b) {
    b.faults().silent.insert(7);
    return 0;
  });
  r = bus.sync_read(126, 21, ids);
  for (const auto& s : r) EXPECT_EQ(s.data.has_value(), s.id != 7) << "servo " << int(s.id);
  EXPECT_EQ(bus.counters().timeouts, 1u);
}

TEST(Protocol2Bus, SyncWriteMovesEveryServoToItsGoal) {
  const auto ids = ids_upto(9);
  Emulator emulator(x_bus(ids));
  SerialPort port(emulator.port(), 57600);
  Protocol2Bus bus(port, kTimeout);
  std::vector<p2::SyncWriteEntry> torque, goals;
  for (auto id : ids) {
    torque.push_back({id, {1}});
    goals.push_back({id, p2::little_endian_bytes(2048 + 10 * id, 4)});
  }
  bus.sync_write(64, 1, torque);
  bus.sync_write(116, 4, goals);
  std::vector<SyncReadReply> r;
  for (int attempt = 0; attempt < 100; ++attempt) {  // 90 counts at 61 rpm: 22 ms
    r = bus.sync_read(132, 4, ids);
    bool there = true;
    for (const auto& s : r) there = there && s.data && p2::little_endian_value(*s.data) == 2048 + 10 * s.id;
    if (there) break;
    std::this_thread::sleep_for(5ms);
  }
  for (const auto& s : r) {
    ASSERT_TRUE(s.data);
    EXPECT_EQ(p2::little_endian_value(*s.data), 2048 + 10 * s.id);
  }
}

TEST(BusToolsProtocol2, ScanFindsEachProtocolsServosAndAutoFindsBoth) {
  Emulator x(x_bus({3, 4}));
  Emulator ax({5});
  const unsigned x_rate[] = {57600}, ax_rate[] = {1000000};
  const std::uint8_t ids[] = {1, 2, 3, 4, 5, 6};
  const robot::DxlProtocol v1[] = {robot::DxlProtocol::v1}, v2[] = {robot::DxlProtocol::v2};
  auto found = scan_bus(x.port(), x_rate, ids, {}, v2);
  ASSERT_EQ(found.size(), 2u);
  EXPECT_EQ(found[0].id, 3);
  EXPECT_EQ(found[0].protocol, robot::DxlProtocol::v2);
  EXPECT_EQ(found[0].model, 1060);
  EXPECT_EQ(found[0].model_name, "XL430-W250");
  EXPECT_DOUBLE_EQ(found[0].voltage, 12.0);
  EXPECT_EQ(found[0].temperature, 32);
  EXPECT_TRUE(scan_bus(x.port(), x_rate, ids, {}, v1).empty());  // X servos ignore Protocol 1.0
  found = scan_bus(ax.port(), ax_rate, ids);                     // both protocols
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0].protocol, robot::DxlProtocol::v1);
  EXPECT_EQ(found[0].model_name, "AX-12A");
  EXPECT_EQ(scan_bus(x.port(), x_rate, ids).size(), 2u);
}

TEST(BusToolsProtocol2, BaudRegistersFollowEachProtocolsTable) {
  EXPECT_EQ(baud_register(57600, robot::DxlProtocol::v2), 1);
  EXPECT_EQ(baud_register(1000000, robot::DxlProtocol::v2), 3);
  EXPECT_EQ(baud_register(4000000, robot::DxlProtocol::v2), 6);
  EXPECT_THROW(baud_register(500000, robot::DxlProtocol::v2), BusToolError);
  EXPECT_THROW(baud_register(2000000, robot::DxlProtocol::v1), BusToolError);  // an AX-12A's fastest is 1 Mbps
}

TEST(BusToolsProtocol2, RenumberChangeBaudReadAndCalibrate) {
  Emulator emulator(x_bus({1, 2}));
  {
    SerialPort port(emulator.port(), 57600);
    Protocol2Bus bus(port, kTimeout);
    bus.write_value(1, 64, 1, 1);  // torque on: set-id must switch it off to write the EEPROM
    set_servo_id(bus, 1, 9);
    EXPECT_TRUE(bus.ping(9));
    EXPECT_FALSE(bus.ping(1));
    EXPECT_THAT([&] { set_servo_id(bus, 9, 2); }, ThrowsMessage<BusToolError>(HasSubstr("already answers as id 2")))
        << "a taken id was accepted";
  }
  set_servo_baud(emulator.port(), 57600, 2, 2000000, robot::DxlProtocol::v2);
  SerialPort fast(emulator.port(), 2000000);
  Protocol2Bus bus(fast, kTimeout);
  ASSERT_TRUE(bus.ping(2));
  emulator.with_x_bus([](VirtualXBus& b) {
    b.servo(2)->place(2148, 2148);
    b.servo(2)->overload();
    return 0;
  });
  const auto reading = read_servo(bus, 2);
  ASSERT_TRUE(reading);
  EXPECT_EQ(reading->position, 2148);
  EXPECT_EQ(reading->operating_mode, 3);
  EXPECT_TRUE(reading->error.alert());
  EXPECT_EQ(hardware_error_names(reading->hardware_error), "overload");
  HardwareConfig c;
  for (auto& j : c.joints) {
    j.id = 2;
    j.model = &robot::servo_model("XL430-W250");
  }
  const HardwareConfig calibrated = calibrate_offsets(bus, c);
  EXPECT_NEAR(calibrated.joints[0].offset, -100 * 2 * std::numbers::pi / 4096, 1e-12);
}

TEST(Emulator, WireTimeHoldsRepliesForTheirTimeOnTheLine) {
  // One Sync Read of 21 bytes from 18 servos at 57 600 bps: (14 + 4 + 18 instruction bytes and
  // 18 x 32 reply bytes) x 10 bits = 106 ms on a real line, plus 18 x 500 us of Return Delay.
  auto options = x_bus(ids_upto(18));
  options.wire_time = true;
  Emulator emulator(options);
  SerialPort port(emulator.port(), 57600);
  Protocol2Bus bus(port, 500ms);
  const auto ids = ids_upto(18);
  const auto start = std::chrono::steady_clock::now();
  const auto r = bus.sync_read(126, 21, ids);
  const auto took = std::chrono::steady_clock::now() - start;
  for (const auto& s : r) ASSERT_TRUE(s.data);
  EXPECT_GE(took, 100ms + 9ms);  // the replies alone (the instruction may reach the emulator in pieces)
}
