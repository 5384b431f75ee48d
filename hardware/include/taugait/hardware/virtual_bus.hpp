// Nine AX-12A servos in software, byte-accurate to the control table (robot.md 2.2): EEPROM and
// RAM areas with their defaults, read-only registers, range checks, Status Return Level, the
// silence of broadcasts, and the error bits for angle limit, range, checksum and instruction.
// Simple dynamics: a servo with torque on moves toward its goal at its Moving Speed (0 = full
// speed, 59 rpm) and reports position, speed, a load figure, voltage and temperature. Faults can
// be injected: dropped or corrupted replies, a servo that stops answering, an overload shutdown
// that zeroes Torque Limit (recovered by writing Torque Limit again).
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <random>
#include <set>
#include <span>
#include <vector>

#include <taugait/hardware/protocol1.hpp>

namespace taugait::hardware {

namespace ax12_address {
inline constexpr std::uint8_t model_number = 0, firmware = 2, id = 3, baud_rate = 4, return_delay = 5, cw_limit = 6,
                              ccw_limit = 8, temperature_limit = 11, min_voltage = 12, max_voltage = 13,
                              max_torque = 14, status_return_level = 16, alarm_led = 17, shutdown = 18,
                              torque_enable = 24, led = 25, cw_margin = 26, ccw_margin = 27, cw_slope = 28,
                              ccw_slope = 29, goal_position = 30, moving_speed = 32, torque_limit = 34,
                              present_position = 36, present_speed = 38, present_load = 40, present_voltage = 42,
                              present_temperature = 43, registered = 44, moving = 46, lock = 47, punch = 48;
inline constexpr std::size_t table_size = 50;
}  // namespace ax12_address

class VirtualServo {
 public:
  explicit VirtualServo(std::uint8_t id);
  std::uint8_t id() const { return table_[ax12_address::id]; }
  // Register access as the bus sees it. write() returns the error bits it raises (range).
  std::uint8_t write(std::uint8_t address, std::span<const std::uint8_t> data);
  std::optional<protocol1::Bytes> read(std::uint8_t address, std::uint8_t length) const;
  unsigned word(std::uint8_t address) const { return table_[address] | (table_[address + 1u] << 8); }
  void reset();  // factory defaults, keeping the id (the e-manual: RESET restores ID 1; we keep it for a bus of nine)
  void advance(double dt);
  std::uint8_t status_error() const;  // the standing error bits (angle limit, overload, ...)
  void overload();                    // the alarm: Torque Limit -> 0, overload bit until recovered
  double position_units() const { return position_; }
  void set_registered(std::uint8_t address, protocol1::Bytes data);
  void apply_registered();

 private:
  std::array<std::uint8_t, ax12_address::table_size> table_{};
  double position_ = 512;  // units, continuous
  bool overloaded_ = false;
  std::optional<std::pair<std::uint8_t, protocol1::Bytes>> registered_;
  void set_word(std::uint8_t address, unsigned v);
};

struct Faults {
  double drop_reply = 0;          // probability a reply is not sent
  double corrupt_reply = 0;       // probability a reply gets a wrong checksum
  std::set<std::uint8_t> silent;  // servos that do not answer at all
};

class VirtualBus {
 public:
  explicit VirtualBus(std::vector<std::uint8_t> ids = {0, 1, 2, 3, 4, 5, 6, 7, 8}, std::uint64_t seed = 1);
  // Bytes from the master in; the servos' replies out.
  protocol1::Bytes receive(std::span<const std::uint8_t> bytes);
  void advance(double dt);
  VirtualServo* servo(std::uint8_t id);
  Faults& faults() { return faults_; }
  std::size_t packets_handled() const { return handled_; }

 private:
  void handle(const protocol1::InstructionPacket& p, protocol1::Bytes& out);
  void reply(VirtualServo& s, std::uint8_t error, std::span<const std::uint8_t> params, bool is_ping_or_read,
             protocol1::Bytes& out);
  std::map<std::uint8_t, VirtualServo> servos_;
  protocol1::InstructionDecoder decoder_;
  Faults faults_;
  std::mt19937_64 rng_;
  std::size_t handled_ = 0;
};

}  // namespace taugait::hardware
