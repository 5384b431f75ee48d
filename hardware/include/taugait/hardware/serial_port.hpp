// A serial port for the Dynamixel bus: raw 8N1 through termios at 1 Mbps by default, with our own
// short reply timeouts (the vendor SDK's ~34 ms breaks a 25 ms bus cycle; docs/hardware.md 3), and the
// pseudo-terminal pair the virtual bus sits behind.
#pragma once

#include <chrono>
#include <cstdint>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include <taugait/errors/errors.hpp>

namespace taugait::hardware {

// Opening, configuring, reading or writing the port failed; the message names the port and why.
struct SerialError : Unavailable {
  using Unavailable::Unavailable;
};

// The rates a port can be set to here (termios), ascending; and as text for messages.
const std::vector<unsigned>& supported_bauds();
std::string supported_bauds_text();
// The rate a tty (either end of a pty) is set to now, in bps; 0 when it is none of supported_bauds().
unsigned line_baud(int fd);

class SerialPort {
 public:
  // Opens `path` raw 8N1 at `baud` (one of supported_bauds()) and takes it exclusively (flock):
  // SerialError naming the port when it is missing, not a tty, or in use by another process.
  SerialPort(const std::string& path, unsigned baud = 1000000);
  ~SerialPort();
  SerialPort(const SerialPort&) = delete;
  SerialPort& operator=(const SerialPort&) = delete;

  // SerialError when the device does not take the bytes within 4x their wire time + 20 ms.
  void write_all(std::span<const std::uint8_t> bytes);
  // Reads what arrives within `timeout` (returns as soon as something came); empty on timeout.
  std::vector<std::uint8_t> read_some(std::chrono::microseconds timeout);
  void flush_input();  // drop unread bytes (after a timeout, to resynchronise)
  const std::string& path() const { return path_; }
  int fd() const { return fd_; }

 private:
  std::string path_;
  unsigned baud_ = 1000000;
  int fd_ = -1;
};

// A pseudo-terminal: the master end for the emulator, the slave path for the bridge.
class PseudoTerminal {
 public:
  PseudoTerminal();
  ~PseudoTerminal();
  PseudoTerminal(const PseudoTerminal&) = delete;
  PseudoTerminal& operator=(const PseudoTerminal&) = delete;
  int master_fd() const { return master_; }
  const std::string& slave_path() const { return slave_; }

 private:
  int master_ = -1;
  std::string slave_;
};

}  // namespace taugait::hardware
