#include <taugait/hardware/emulator.hpp>

#include <poll.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <deque>
#include <thread>

namespace taugait::hardware {

Emulator::Emulator(std::vector<std::uint8_t> ids, std::chrono::microseconds adapter_latency)
    : bus_(std::move(ids)), latency_(adapter_latency) {
  thread_ = std::thread([this] { run(); });
}

Emulator::~Emulator() {
  stop_ = true;
  thread_.join();
}

void Emulator::run() {
  using Clock = std::chrono::steady_clock;
  auto last = Clock::now();
  std::uint8_t buf[1024];
  std::deque<std::pair<Clock::time_point, protocol1::Bytes>> held;  // replies waiting out the latency
  while (!stop_) {
    if (deaf_) {
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
      continue;
    }
    pollfd p{pty_.master_fd(), POLLIN, 0};
    timespec wait{0, 1000000};  // 1 ms, or until the next held reply is due
    if (!held.empty()) {
      const auto left = std::max(Clock::duration::zero(), held.front().first - Clock::now());
      if (left < std::chrono::milliseconds(1))
        wait.tv_nsec = std::chrono::duration_cast<std::chrono::nanoseconds>(left).count();
    }
    ::ppoll(&p, 1, &wait, nullptr);
    protocol1::Bytes reply;
    {
      std::lock_guard lock(mutex_);
      bus_.set_line_baud(line_baud(pty_.master_fd()));
      if (p.revents & POLLIN) {
        const ssize_t n = ::read(pty_.master_fd(), buf, sizeof buf);
        if (n > 0) reply = bus_.receive(std::span<const std::uint8_t>(buf, static_cast<std::size_t>(n)));
      }
      const auto now = Clock::now();
      bus_.advance(std::chrono::duration<double>(now - last).count());
      last = now;
    }
    if (!reply.empty()) held.emplace_back(Clock::now() + latency_, std::move(reply));
    while (!held.empty() && held.front().first <= Clock::now()) {
      const protocol1::Bytes& out = held.front().second;
      std::size_t done = 0;
      while (done < out.size()) {
        const ssize_t n = ::write(pty_.master_fd(), out.data() + done, out.size() - done);
        if (n > 0)
          done += static_cast<std::size_t>(n);
        else
          break;
      }
      held.pop_front();
    }
  }
}

}  // namespace taugait::hardware
