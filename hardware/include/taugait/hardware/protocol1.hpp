// Dynamixel Protocol 1.0 (docs/hardware.md 2; the ROBOTIS e-manual's protocol1 page).
//   instruction: FF FF ID LEN INST P1..Pn CHK     LEN = n + 2
//   status:      FF FF ID LEN ERR  P1..Pn CHK     CHK = ~(ID + LEN + INST|ERR + sum P) & 0xFF
// The encoder builds instruction packets; the decoder reads status packets from a byte stream,
// resynchronising on the next FF FF after garbage and refusing bad checksums and lengths.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace taugait::hardware::protocol1 {

using Bytes = std::vector<std::uint8_t>;

inline constexpr std::uint8_t kBroadcastId = 0xFE;
inline constexpr std::uint8_t kMaxServoId = 0xFD;  // the highest id a servo (and so a status packet) can have
inline constexpr std::size_t kStatusOverhead = 6;  // FF FF ID LEN ERR ... CHK: a status packet is its parameters + 6

enum class Instruction : std::uint8_t {
  ping = 0x01,
  read = 0x02,
  write = 0x03,
  reg_write = 0x04,
  action = 0x05,
  reset = 0x06,
  sync_write = 0x83,
};

// The status packet's error byte, bit by bit.
struct ErrorFlags {
  std::uint8_t bits = 0;
  bool input_voltage() const { return bits & 0x01; }
  bool angle_limit() const { return bits & 0x02; }
  bool overheating() const { return bits & 0x04; }
  bool range() const { return bits & 0x08; }
  bool checksum() const { return bits & 0x10; }
  bool overload() const { return bits & 0x20; }
  bool instruction() const { return bits & 0x40; }
  bool any() const { return bits != 0; }
  std::string describe() const;  // "overload, overheating" or "none"
};

std::uint8_t checksum(std::span<const std::uint8_t> id_to_last_param);

Bytes instruction_packet(std::uint8_t id, Instruction inst, std::span<const std::uint8_t> params = {});
Bytes ping(std::uint8_t id);
Bytes read(std::uint8_t id, std::uint8_t address, std::uint8_t length);
Bytes write(std::uint8_t id, std::uint8_t address, std::span<const std::uint8_t> data);
Bytes reg_write(std::uint8_t id, std::uint8_t address, std::span<const std::uint8_t> data);
Bytes action(std::uint8_t id = kBroadcastId);
Bytes reset(std::uint8_t id);
// SYNC_WRITE to `address`: `entries` of (id, data of `length` bytes each).
struct SyncEntry {
  std::uint8_t id;
  Bytes data;
};
Bytes sync_write(std::uint8_t address, std::uint8_t length, std::span<const SyncEntry> entries);

struct StatusPacket {
  std::uint8_t id = 0;
  ErrorFlags error;
  Bytes params;
  bool operator==(const StatusPacket& o) const {
    return id == o.id && error.bits == o.error.bits && params == o.params;
  }
};

// Parses a status-packet stream. Feed it bytes as they come (split reads are fine); take the
// packets out with next(). Garbage before a header, packets with a bad checksum or an impossible
// length (the SDK's limits: id <= 0xFD, LEN <= 250, error < 0x80) are dropped and counted, and the
// decoder resynchronises on the next FF FF.
class StatusDecoder {
 public:
  void feed(std::span<const std::uint8_t> bytes);
  std::optional<StatusPacket> next();
  void clear();  // drop everything buffered (after a timeout, before a new transaction)
  std::size_t bad_checksums() const { return bad_checksums_; }
  std::size_t bad_packets() const { return bad_packets_; }
  std::size_t skipped_bytes() const { return skipped_; }

 private:
  Bytes buffer_;
  std::size_t bad_checksums_ = 0, bad_packets_ = 0, skipped_ = 0;
};

// Instruction packets, for the virtual bus's side: the same framing with INST in place of ERR.
struct InstructionPacket {
  std::uint8_t id = 0;
  std::uint8_t instruction = 0;
  Bytes params;
};
class InstructionDecoder {
 public:
  void feed(std::span<const std::uint8_t> bytes);
  // A packet, or nullopt; `checksum_error` tells that a candidate failed its checksum, and
  // `bad_id` whom it was for (a servo answers that with the checksum error bit).
  std::optional<InstructionPacket> next(bool* checksum_error = nullptr, std::uint8_t* bad_id = nullptr);

 private:
  Bytes buffer_;
};

Bytes status_packet(std::uint8_t id, std::uint8_t error, std::span<const std::uint8_t> params = {});

}  // namespace taugait::hardware::protocol1
