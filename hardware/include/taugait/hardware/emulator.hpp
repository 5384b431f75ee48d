// The virtual bus behind a pseudo-terminal (`taugait emulator`): a thread reads what the master
// writes to the pty, answers as the servos would, and advances their dynamics in real time. The
// servos hear only the baud rate the port is set to (the pty carries the master's termios), and
// an adapter latency can be emulated: each reply is held back that long, as an FTDI chip holds a
// short packet until its latency timer expires (16 ms by default, 1 ms when tuned).
#pragma once

#include <atomic>
#include <chrono>
#include <mutex>
#include <string>
#include <thread>

#include <taugait/hardware/serial_port.hpp>
#include <taugait/hardware/virtual_bus.hpp>

namespace taugait::hardware {

class Emulator {
 public:
  explicit Emulator(std::vector<std::uint8_t> ids = {0, 1, 2, 3, 4, 5, 6, 7, 8},
                    std::chrono::microseconds adapter_latency = std::chrono::microseconds(0));
  ~Emulator();
  const std::string& port() const { return pty_.slave_path(); }
  // Runs `fn(bus)` with the bus locked (to inspect servos or inject faults).
  template <class Fn>
  auto with_bus(Fn&& fn) {
    std::lock_guard lock(mutex_);
    return fn(bus_);
  }
  // A device that stops taking data: nothing is read from the pty, so its buffer fills and the
  // master's writes stall (a USB adapter whose far side hangs).
  void stop_reading(bool stop) { deaf_ = stop; }

 private:
  void run();
  PseudoTerminal pty_;
  VirtualBus bus_;
  std::mutex mutex_;
  std::atomic<bool> stop_{false};
  std::atomic<bool> deaf_{false};
  std::chrono::microseconds latency_;
  std::thread thread_;
};

}  // namespace taugait::hardware
