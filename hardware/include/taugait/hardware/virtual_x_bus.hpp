// X-series servos (XL430-W250, XM430-W350) in software on a Protocol 2.0 bus, the counterpart of
// VirtualBus (docs/hardware.md, "The emulator's X-series servos"). Byte-accurate to the control
// table from address 0 to 147 (Present Temperature): EEPROM and RAM defaults, read-only
// registers, value ranges, EEPROM writable only with torque off, Status Return Level, Operating
// Mode, the Hardware Error Status register with its alert bit in every status packet, and what
// clears it (Reboot). Instructions: Ping (unicast and broadcast), Read, Write, Reg Write, Action,
// Factory Reset, Reboot, Sync Read, Sync Write, Bulk Read, Bulk Write.
//
// Simple dynamics in position control mode: with torque on a servo moves toward Goal Position at
// Profile Velocity (0 = as fast as it can, the model's no-load speed) and reports position,
// velocity, load or current, voltage and temperature. Faults as on VirtualBus: dropped or
// corrupted replies, silent servos, an overload (Hardware Error Status bit 5: torque off until a
// Reboot), overheating and a supply outside the voltage limits.
//
// Not emulated: the indirect addresses (reading or writing past 147 is an Access Error), the
// other operating modes' dynamics (their goals are stored, the horn holds still), Homing Offset,
// Drive Mode's direction bit, the Bus Watchdog and the Secondary ID.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <random>
#include <span>
#include <vector>

#include <taugait/hardware/control_table.hpp>
#include <taugait/hardware/protocol2.hpp>
#include <taugait/hardware/virtual_bus.hpp>
#include <taugait/robot/servo_model.hpp>

namespace taugait::hardware {

class VirtualXServo {
 public:
  static constexpr std::size_t kTableSize = 148;  // up to Present Temperature (146) and Backup Ready (147)

  VirtualXServo(const robot::ServoModel& model, std::uint8_t id);
  const robot::ServoModel& model() const { return *model_; }
  std::uint8_t id() const { return table_[7]; }
  // Register access as the bus sees it: the Protocol 2.0 error code (0 = done).
  std::uint8_t write(std::uint16_t address, std::span<const std::uint8_t> data);
  // The bytes, or the error code (Access Error past the table, Data Length Error for 0 bytes).
  std::optional<protocol2::Bytes> read(std::uint16_t address, std::uint16_t length, std::uint8_t* error) const;
  std::int64_t value(std::uint16_t address, std::uint8_t size) const;  // little-endian, sign-extended for 4 bytes
  std::uint8_t hardware_error() const { return table_[70]; }
  std::uint8_t status_return_level() const { return table_[68]; }
  unsigned baud() const;  // bps of its Baud Rate register
  unsigned return_delay_us() const { return 2u * table_[9]; }
  void reboot();  // RAM to its defaults, Hardware Error Status cleared
  void factory_reset(protocol2::ResetScope scope);
  void set_registered(std::uint16_t address, protocol2::Bytes data);
  bool apply_registered();  // false when nothing was registered
  void advance(double dt);
  void overload();  // Hardware Error Status bit 5; torque off (Shutdown's default)

  // Test and bench hooks, as on VirtualServo.
  void place(double position_count, std::int64_t goal_count);
  void set_temperature(double celsius) { temperature_ = celsius; }
  void set_voltage(double volts) { voltage_ = volts; }
  std::size_t eeprom_bytes_written() const { return eeprom_bytes_written_; }

 private:
  void set(std::uint16_t address, std::uint8_t size, std::int64_t v);
  void ram_defaults();
  void raise(std::uint8_t bits);  // sets Hardware Error Status; a bit selected in Shutdown turns torque off

  const robot::ServoModel* model_;
  std::array<std::uint8_t, kTableSize> table_{};
  double position_ = 2048;  // counts, continuous
  double temperature_ = 32, voltage_ = 12.0;
  std::size_t eeprom_bytes_written_ = 0;
  std::optional<std::pair<std::uint16_t, protocol2::Bytes>> registered_;
};

class VirtualXBus {
 public:
  explicit VirtualXBus(const robot::ServoModel& model,
                       const std::vector<std::uint8_t>& ids = {0, 1, 2, 3, 4, 5, 6, 7, 8}, std::uint64_t seed = 1);
  // Bytes from the master in; the servos' replies out (Sync Read and Bulk Read: in the order the
  // instruction lists the ids; a silent servo leaves a gap, the others still answer).
  protocol2::Bytes receive(std::span<const std::uint8_t> bytes);
  void advance(double dt);
  VirtualXServo* servo(std::uint8_t id);
  Faults& faults() { return faults_; }
  void set_line_baud(unsigned bps) { line_baud_ = bps; }
  std::size_t packets_handled() const { return handled_; }
  // The Return Delay Times of the replies the last receive() produced (the emulator's wire time).
  unsigned last_return_delays_us() const { return last_delays_us_; }

 private:
  void handle(const protocol2::InstructionPacket& p, protocol2::Bytes& out);
  void handle_broadcast(const protocol2::InstructionPacket& p, protocol2::Bytes& out);
  void handle_one(VirtualXServo& s, const protocol2::InstructionPacket& p, protocol2::Bytes& out);
  void ping_reply(VirtualXServo& s, protocol2::Bytes& out);
  void read_reply(VirtualXServo& s, std::uint16_t address, std::uint16_t length, protocol2::Bytes& out);
  // What a reply answers decides whether Status Return Level lets it out (1: pings and reads).
  enum class Answering { ping, read, other };
  void reply(VirtualXServo& s, std::uint8_t error, std::span<const std::uint8_t> params, Answering what,
             protocol2::Bytes& out);
  bool hears(const VirtualXServo& s) const;
  bool answers(const VirtualXServo& s) const;

  std::vector<VirtualXServo> servos_;  // never resized: servo() pointers stay valid
  protocol2::PacketDecoder decoder_;
  Faults faults_;
  std::mt19937_64 rng_;
  std::size_t handled_ = 0;
  unsigned line_baud_ = 0, last_delays_us_ = 0;
};

}  // namespace taugait::hardware
