// Nine AX-12A servos in software, byte-accurate to the control table (docs/hardware.md 1): EEPROM and
// RAM areas with their defaults, read-only registers, range checks, Status Return Level, the
// silence of broadcasts, and the error bits for angle limit, range, checksum and instruction.
// Simple dynamics: a servo with torque on moves toward its goal at its Moving Speed (0 = full
// speed, 59 rpm) and reports position, speed, a load figure, voltage and temperature. Faults can
// be injected: dropped or corrupted replies, a servo that stops answering, an overload shutdown
// that zeroes Torque Limit (recovered by writing Torque Limit again), overheating and a supply
// voltage outside the servo's limits (the alarm bits; a condition selected in the Shutdown register
// zeroes Torque Limit, as the e-manual says). A servo hears only packets sent at its own baud rate
// (the Baud Rate register) once the bus is told the line's rate.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <random>
#include <set>
#include <span>
#include <vector>

#include <taugait/hardware/control_table.hpp>
#include <taugait/hardware/protocol1.hpp>

namespace taugait::hardware {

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
  unsigned baud() const { return 2000000u / (table_[ax12_address::baud_rate] + 1u); }  // bps

  // Test and bench hooks: where the horn is (torque off, so nothing moves it) and what the servo
  // holds in Goal Position; its temperature (deg C) and supply (V).
  void place(double position_units, unsigned goal_units);
  void set_temperature(double celsius) { temperature_ = celsius; }
  void set_voltage(double volts) {
    table_[ax12_address::present_voltage] = static_cast<std::uint8_t>(std::lround(volts * 10));
  }
  // Bytes written into the EEPROM area (addresses < 24), the wear that matters.
  std::size_t eeprom_bytes_written() const { return eeprom_bytes_written_; }
  // The first goals this servo was given (value, Moving Speed and Torque Enable at that moment).
  struct GoalWrite {
    unsigned goal, speed;
    bool torque;
  };
  const std::vector<GoalWrite>& goal_writes() const { return goal_writes_; }

 private:
  std::array<std::uint8_t, ax12_address::table_size> table_{};
  double position_ = 512;  // units, continuous
  double temperature_ = 32;
  bool overloaded_ = false;
  std::size_t eeprom_bytes_written_ = 0;
  std::vector<GoalWrite> goal_writes_;  // capped (kGoalLog) so a long emulator run stays small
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
  explicit VirtualBus(const std::vector<std::uint8_t>& ids = {0, 1, 2, 3, 4, 5, 6, 7, 8}, std::uint64_t seed = 1);
  // Bytes from the master in; the servos' replies out.
  protocol1::Bytes receive(std::span<const std::uint8_t> bytes);
  void advance(double dt);
  VirtualServo* servo(std::uint8_t id);
  Faults& faults() { return faults_; }
  // The line's rate (bps) as the port is set now; 0 = every servo hears every packet.
  void set_line_baud(unsigned bps) { line_baud_ = bps; }
  std::size_t packets_handled() const { return handled_; }
  // The Return Delay Times of the replies the last receive() produced (the emulator's wire time).
  unsigned last_return_delays_us() const { return last_delays_us_; }

 private:
  void handle(const protocol1::InstructionPacket& p, protocol1::Bytes& out);
  void reply(VirtualServo& s, std::uint8_t error, std::span<const std::uint8_t> params, bool is_ping_or_read,
             protocol1::Bytes& out);
  std::vector<VirtualServo> servos_;  // never resized after construction: servo() pointers stay valid
  protocol1::InstructionDecoder decoder_;
  Faults faults_;
  std::mt19937_64 rng_;
  std::size_t handled_ = 0;
  unsigned line_baud_ = 0, last_delays_us_ = 0;
  bool hears(const VirtualServo& s) const;
};

}  // namespace taugait::hardware
