#include <taugait/hardware/emulator.hpp>

#include <poll.h>
#include <unistd.h>

#include <chrono>
#include <thread>

namespace taugait::hardware {

Emulator::Emulator(std::vector<std::uint8_t> ids) : bus_(std::move(ids)), thread_([this] { run(); }) {}

Emulator::~Emulator() {
  stop_ = true;
  thread_.join();
}

void Emulator::run() {
  auto last = std::chrono::steady_clock::now();
  std::uint8_t buf[1024];
  while (!stop_) {
    if (deaf_) {
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
      continue;
    }
    pollfd p{pty_.master_fd(), POLLIN, 0};
    ::poll(&p, 1, 1);
    protocol1::Bytes reply;
    {
      std::lock_guard lock(mutex_);
      if (p.revents & POLLIN) {
        const ssize_t n = ::read(pty_.master_fd(), buf, sizeof buf);
        if (n > 0) reply = bus_.receive(std::span<const std::uint8_t>(buf, static_cast<std::size_t>(n)));
      }
      const auto now = std::chrono::steady_clock::now();
      bus_.advance(std::chrono::duration<double>(now - last).count());
      last = now;
    }
    std::size_t done = 0;
    while (done < reply.size()) {
      const ssize_t n = ::write(pty_.master_fd(), reply.data() + done, reply.size() - done);
      if (n > 0)
        done += static_cast<std::size_t>(n);
      else
        break;
    }
  }
}

}  // namespace taugait::hardware
