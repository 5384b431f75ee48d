// The X-series servo models and the Protocol 2.0 virtual bus, driven with packets built by the
// codec (no pty): the control table's defaults and rules (EEPROM only with torque off, ranges,
// limits, whole registers, read-only registers), Status Return Level, the Hardware Error Status
// with its alert bit and what clears it, Sync Read in the order asked with a silent servo's gap,
// Sync and Bulk Write, broadcast ping, and a CRC error answered as one.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <taugait/hardware/virtual_x_bus.hpp>
#include <taugait/robot/servo_model.hpp>

using namespace taugait;
using namespace taugait::hardware;
namespace p2 = protocol2;

using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

namespace {
const robot::ServoModel& xl430() {
  return robot::servo_model("XL430-W250");
}
std::vector<p2::StatusPacket> replies(VirtualXBus& bus, const p2::Bytes& packet) {
  p2::StatusDecoder d;
  d.feed(bus.receive(packet));
  std::vector<p2::StatusPacket> out;
  while (auto s = d.next()) out.push_back(*s);
  return out;
}
p2::StatusPacket one_reply(VirtualXBus& bus, const p2::Bytes& packet) {
  auto r = replies(bus, packet);
  EXPECT_EQ(r.size(), 1u);
  return r.empty() ? p2::StatusPacket{} : r.front();
}
std::uint8_t write_error(VirtualXBus& bus, std::uint8_t id, std::uint16_t address, std::int64_t value,
                         std::uint8_t size) {
  return one_reply(bus, p2::write(id, address, p2::little_endian_bytes(value, size))).error.code();
}
std::int64_t value_of(const p2::StatusPacket& s) {
  return p2::little_endian_value(s.params);
}
}  // namespace

TEST(ServoModels, KnowTheirProtocolsUnitsAndAddressesAndRefuseAnUnknownName) {
  const auto& ax = robot::servo_model("ax12a");
  const auto& xl = robot::servo_model("XL430");
  const auto& xm = robot::servo_model("xm430-w350");
  EXPECT_EQ(ax.name, "AX-12A");
  EXPECT_EQ(ax.protocol, robot::DxlProtocol::v1);
  EXPECT_EQ(xl.protocol, robot::DxlProtocol::v2);
  EXPECT_EQ(xl.model_number, 1060);
  EXPECT_EQ(xm.model_number, 1020);
  EXPECT_EQ(robot::servo_model_of_number(1020), &xm);
  EXPECT_EQ(xl.present_position.address, 132);
  EXPECT_EQ(xl.present_position.size, 4);
  EXPECT_FALSE(ax.hardware_error_status.exists());
  // 4096 counts a turn, 2048 at 0 rad; AX: 1024 over 300 degrees, 512 at 0 rad.
  EXPECT_EQ(xl.position_count(0), 2048);
  EXPECT_EQ(xl.position_count(std::numbers::pi / 2), 3072);
  EXPECT_EQ(xl.position_count(-10), 0);
  EXPECT_EQ(xl.position_count(std::nan("")), 0);
  EXPECT_EQ(ax.position_count(0), 512);
  EXPECT_NEAR(xl.position_rad(1024), -std::numbers::pi / 2, 1e-12);
  EXPECT_GT(xm.stall_torque_nm, xl.stall_torque_nm);
  EXPECT_THAT([&] { robot::servo_model("MX-28"); },
              ThrowsMessage<std::invalid_argument>(AllOf(HasSubstr("'MX-28'"), HasSubstr("XM430-W350"))))
      << "an unknown model was accepted";
  EXPECT_EQ(robot::find_servo_model("xl"), nullptr);  // too short to be a name
}

TEST(VirtualXBus, PingAndReadGiveTheControlTablesDefaults) {
  VirtualXBus bus(xl430(), {1, 2});
  const auto ping = one_reply(bus, p2::ping(2));
  EXPECT_EQ(ping.id, 2);
  ASSERT_EQ(ping.params.size(), 3u);
  EXPECT_EQ(ping.params[0] | (ping.params[1] << 8), 1060);
  const auto eeprom = one_reply(bus, p2::read(1, 0, 64));
  ASSERT_EQ(eeprom.params.size(), 64u);
  EXPECT_EQ(eeprom.params[7], 1);    // ID
  EXPECT_EQ(eeprom.params[8], 1);    // 57 600 bps
  EXPECT_EQ(eeprom.params[9], 250);  // Return Delay Time: 500 us
  EXPECT_EQ(eeprom.params[11], 3);   // position control
  EXPECT_EQ(eeprom.params[31], 72);  // Temperature Limit
  EXPECT_EQ(eeprom.params[63], 52);  // Shutdown: overheating, electrical shock, overload
  EXPECT_EQ(p2::little_endian_value(std::span(eeprom.params).subspan(48, 4)), 4095);
  EXPECT_EQ(value_of(one_reply(bus, p2::read(1, 146, 1))), 32);   // Present Temperature
  EXPECT_EQ(value_of(one_reply(bus, p2::read(1, 144, 2))), 120);  // 12.0 V
  VirtualXBus xm(robot::servo_model("XM430-W350"), {1});
  EXPECT_EQ(value_of(one_reply(xm, p2::read(1, 38, 2))), 1193);     // Current Limit, an XM register
  EXPECT_EQ(one_reply(bus, p2::read(1, 140, 20)).error.code(), 7);  // past the emulated table
  EXPECT_TRUE(replies(bus, p2::ping(9)).empty());                   // nobody there
}

TEST(VirtualXBus, WritesFollowTheControlTablesRules) {
  VirtualXBus bus(xl430(), {1});
  EXPECT_EQ(write_error(bus, 1, 11, 1, 1), 0);  // Operating Mode: velocity, with torque off
  EXPECT_EQ(write_error(bus, 1, 11, 3, 1), 0);
  EXPECT_EQ(write_error(bus, 1, 11, 5, 1), 4);  // current-based position: an XM mode, not an XL one
  EXPECT_EQ(write_error(bus, 1, 64, 1, 1), 0);  // torque on
  EXPECT_EQ(write_error(bus, 1, 11, 1, 1), 7);  // EEPROM with torque on: Access Error
  EXPECT_EQ(write_error(bus, 1, 116, 3000, 4), 0);
  EXPECT_EQ(write_error(bus, 1, 116, 5000, 4), 4);  // beyond the register's range
  EXPECT_EQ(write_error(bus, 1, 132, 0, 4), 7);     // Present Position is read-only
  EXPECT_EQ(write_error(bus, 1, 116, 3000, 2), 5);  // half a 4-byte register
  EXPECT_EQ(write_error(bus, 1, 64, 0, 1), 0);
  EXPECT_EQ(write_error(bus, 1, 48, 3500, 4), 0);   // Max Position Limit
  EXPECT_EQ(write_error(bus, 1, 116, 3600, 4), 6);  // beyond it: Data Limit Error
  // A refused write changes nothing, not even the registers before the bad one.
  const p2::Bytes both = {0x01, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0xFF};  // LED = 1, then reserved 66..
  EXPECT_EQ(one_reply(bus, p2::write(1, 65, both)).error.code(), 7);
  EXPECT_EQ(value_of(one_reply(bus, p2::read(1, 65, 1))), 0);
  EXPECT_GT(bus.servo(1)->eeprom_bytes_written(), 0u);
}

TEST(VirtualXBus, StatusReturnLevelDecidesWhatIsAnswered) {
  VirtualXBus bus(xl430(), {1});
  EXPECT_TRUE(replies(bus, p2::write(1, 68, p2::Bytes{1})).empty());  // its own reply is already at level 1
  EXPECT_TRUE(replies(bus, p2::write(1, 65, p2::Bytes{1})).empty());
  EXPECT_EQ(value_of(one_reply(bus, p2::read(1, 65, 1))), 1);  // reads still answered
  EXPECT_TRUE(replies(bus, p2::write(1, 68, p2::Bytes{0})).empty());
  EXPECT_TRUE(replies(bus, p2::read(1, 65, 1)).empty());
  EXPECT_EQ(replies(bus, p2::ping(1)).size(), 1u);  // a ping always is
}

TEST(VirtualXBus, AHardwareErrorSetsTheAlertBitAndHoldsTorqueOffUntilAReboot) {
  VirtualXBus bus(xl430(), {1});
  EXPECT_EQ(write_error(bus, 1, 64, 1, 1), 0);
  bus.servo(1)->overload();
  const auto alerted = one_reply(bus, p2::read(1, 70, 1));
  EXPECT_TRUE(alerted.error.alert());
  EXPECT_EQ(alerted.params[0], x_error::overload);
  EXPECT_EQ(value_of(one_reply(bus, p2::read(1, 64, 1))), 0);  // torque went off
  one_reply(bus, p2::write(1, 64, p2::Bytes{1}));
  EXPECT_EQ(value_of(one_reply(bus, p2::read(1, 64, 1))), 0);  // and stays off
  EXPECT_EQ(one_reply(bus, p2::reboot(1)).error.code(), 0);    // answered before it reboots
  const auto cleared = one_reply(bus, p2::read(1, 70, 1));
  EXPECT_FALSE(cleared.error.alert());
  EXPECT_EQ(cleared.params[0], 0);
  EXPECT_EQ(write_error(bus, 1, 64, 1, 1), 0);
  EXPECT_EQ(value_of(one_reply(bus, p2::read(1, 64, 1))), 1);
  // A supply outside the limits is reported while it lasts (Shutdown does not select it).
  bus.servo(1)->set_voltage(15.0);
  bus.advance(0.01);
  const auto low = one_reply(bus, p2::read(1, 70, 1));
  EXPECT_EQ(low.params[0], x_error::input_voltage);
  EXPECT_EQ(value_of(one_reply(bus, p2::read(1, 64, 1))), 1);
  bus.servo(1)->set_voltage(12.0);
  bus.advance(0.01);
  EXPECT_FALSE(one_reply(bus, p2::read(1, 70, 1)).error.alert());
  // Overheating is selected: it latches.
  bus.servo(1)->set_temperature(90);
  bus.advance(0.01);
  bus.servo(1)->set_temperature(30);
  bus.advance(0.01);
  EXPECT_EQ(one_reply(bus, p2::read(1, 70, 1)).params[0], x_error::overheating);
}

TEST(VirtualXBus, SyncReadAnswersInTheOrderAskedAndASilentServoLeavesAGap) {
  VirtualXBus bus(xl430(), {1, 2, 3, 4});
  bus.servo(3)->place(1000, 1000);
  const std::uint8_t ids[] = {4, 3, 1};
  auto r = replies(bus, p2::sync_read(132, 4, ids));
  ASSERT_EQ(r.size(), 3u);
  EXPECT_EQ(r[0].id, 4);
  EXPECT_EQ(r[1].id, 3);
  EXPECT_EQ(value_of(r[1]), 1000);
  EXPECT_EQ(r[2].id, 1);
  EXPECT_EQ(bus.last_return_delays_us(), 3u * 500u);
  bus.faults().silent.insert(3);
  r = replies(bus, p2::sync_read(132, 4, ids));
  ASSERT_EQ(r.size(), 2u);
  EXPECT_EQ(r[0].id, 4);
  EXPECT_EQ(r[1].id, 1);
  const std::uint8_t all[] = {1, 2, 3, 4};
  bus.faults().silent.clear();
  const p2::BulkReadEntry bulk[] = {{2, 7, 1}, {1, 132, 4}};
  r = replies(bus, p2::bulk_read(bulk));
  ASSERT_EQ(r.size(), 2u);
  EXPECT_EQ(r[0].params, p2::Bytes{2});
  EXPECT_EQ(r[1].params.size(), 4u);
  // Broadcast ping: everyone, by id.
  r = replies(bus, p2::ping(p2::kBroadcastId));
  ASSERT_EQ(r.size(), 4u);
  for (std::size_t i = 0; i < 4; ++i) EXPECT_EQ(r[i].id, all[i]);
}

TEST(VirtualXBus, SyncAndBulkWritesAreHeardAndNeverAnswered) {
  VirtualXBus bus(xl430(), {1, 2});
  const p2::SyncWriteEntry torque[] = {{1, {1}}, {2, {1}}};
  EXPECT_TRUE(replies(bus, p2::sync_write(64, 1, torque)).empty());
  const p2::SyncWriteEntry goals[] = {{1, p2::little_endian_bytes(2148, 4)}, {2, p2::little_endian_bytes(1948, 4)}};
  EXPECT_TRUE(replies(bus, p2::sync_write(116, 4, goals)).empty());
  for (int i = 0; i < 100; ++i) bus.advance(0.01);  // 1 s at up to 61 rpm: 100 counts take 24 ms
  EXPECT_EQ(value_of(one_reply(bus, p2::read(1, 132, 4))), 2148);
  EXPECT_EQ(value_of(one_reply(bus, p2::read(2, 132, 4))), 1948);
  const p2::BulkWriteEntry led[] = {{2, 65, {1}}};
  EXPECT_TRUE(replies(bus, p2::bulk_write(led)).empty());
  EXPECT_EQ(value_of(one_reply(bus, p2::read(2, 65, 1))), 1);
  // Profile Velocity caps the speed: 10 x 0.229 rpm = 156 counts/s.
  one_reply(bus, p2::write(1, 112, p2::little_endian_bytes(10, 4)));
  one_reply(bus, p2::write(1, 116, p2::little_endian_bytes(2048, 4)));
  bus.advance(0.5);
  EXPECT_NEAR(static_cast<double>(value_of(one_reply(bus, p2::read(1, 132, 4)))), 2148 - 78.2, 1.0);
  EXPECT_LT(value_of(one_reply(bus, p2::read(1, 128, 4))), 0);  // moving down: negative velocity
}

TEST(VirtualXBus, ACorruptedInstructionIsAnsweredWithACrcError) {
  VirtualXBus bus(xl430(), {1});
  p2::Bytes bad = p2::read(1, 132, 4);
  bad.back() ^= 0x01;
  const auto r = one_reply(bus, bad);
  EXPECT_EQ(r.error.code(), 3);
  EXPECT_EQ(replies(bus, p2::read(1, 132, 4)).size(), 1u);  // and the next packet is heard
  // A Protocol 1.0 packet is not heard at all.
  EXPECT_TRUE(bus.receive(p2::Bytes{0xFF, 0xFF, 0x01, 0x02, 0x01, 0xFB}).empty());
}
