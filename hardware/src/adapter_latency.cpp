#include <taugait/hardware/adapter_latency.hpp>

#include <taugait/hardware/protocol2_bus.hpp>

#include <linux/serial.h>
#include <sys/ioctl.h>

#include <fmt/format.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <system_error>
#include <vector>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <taugait/hardware/ax12_bus.hpp>

namespace taugait::hardware {

namespace fs = std::filesystem;

namespace {

std::optional<int> read_timer(const std::string& file) {
  std::ifstream in(file);
  int v = -1;
  if (!(in >> v) || v < 0) return std::nullopt;
  return v;
}

std::string request_low_latency(int fd) {
  serial_struct ss{};
  if (::ioctl(fd, TIOCGSERIAL, &ss) != 0)
    return std::string("the driver has no serial settings (") + std::generic_category().message(errno) + ")";
  if (ss.flags & ASYNC_LOW_LATENCY) return "";
  ss.flags |= ASYNC_LOW_LATENCY;
  if (::ioctl(fd, TIOCSSERIAL, &ss) != 0)
    return std::string("TIOCSSERIAL refused: ") + std::generic_category().message(errno);
  return "";
}

}  // namespace

AdapterLatency tune_adapter_latency(const std::string& port_path, int fd, std::optional<double> configured_ms,
                                    const std::string& sysfs_root) {
  AdapterLatency a;
  a.low_latency_problem = request_low_latency(fd);
  a.low_latency = a.low_latency_problem.empty();
  // /dev/serial/by-id/... and udev symlinks lead to the tty whose sysfs entry we need.
  std::error_code ec;
  const fs::path real = fs::weakly_canonical(port_path, ec);
  a.device = (ec ? fs::path(port_path) : real).filename().string();
  const bool pty = (ec ? fs::path(port_path) : real).string().rfind("/dev/pts/", 0) == 0;
  const std::string file = sysfs_root + "/bus/usb-serial/devices/" + a.device + "/latency_timer";
  if (fs::exists(file, ec)) {
    a.sysfs_file = file;
    a.found_ms = read_timer(file);
    a.now_ms = a.found_ms;
    if (a.found_ms && *a.found_ms > 1) {
      {
        std::ofstream out(file);
        out << "1\n";
      }
      a.now_ms = read_timer(file);
    }
    if (!a.now_ms || *a.now_ms > 1) {
      a.advice = fmt::format(
          "the adapter's latency timer is {} ms and could not be set to 1 ms here; run\n"
          "  echo 1 | sudo tee {}\n"
          "or, to keep it across reboots, add to /etc/udev/rules.d/99-dynamixel.rules:\n"
          "  ACTION==\"add\", SUBSYSTEM==\"usb-serial\", DRIVER==\"ftdi_sio\", ATTR{{latency_timer}}=\"1\"",
          a.now_ms ? std::to_string(*a.now_ms) : std::string("unreadable"), file);
    }
  }
  if (configured_ms)
    a.planned_ms = *configured_ms;
  else if (a.now_ms)
    a.planned_ms = *a.now_ms;
  else
    a.planned_ms = pty ? 0.0 : 1.0;
  return a;
}

std::optional<double> measure_reply_latency(SerialPort& port, unsigned baud, std::span<const std::uint8_t> ids,
                                            robot::DxlProtocol protocol) {
  Ax12Bus ax(port, std::chrono::milliseconds(100));
  Protocol2Bus x(port, std::chrono::milliseconds(100));
  const bool v1 = protocol == robot::DxlProtocol::v1;
  BusTiming wire;
  wire.baud = baud;
  // A ping and its reply: 6 and 6 bytes on Protocol 1.0, 10 and 14 on 2.0.
  const double wire_ms =
      std::chrono::duration<double, std::milli>(v1 ? wire.expected(6, 6) : wire.expected(10, 14)).count();
  std::vector<double> ms;
  for (int round = 0; round < 3 && ms.size() < 5; ++round) {
    for (std::uint8_t id : ids) {
      const auto t0 = std::chrono::steady_clock::now();
      if (v1 ? !ax.ping(id) : !x.ping(id)) continue;
      const double rtt = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
      ms.push_back(std::max(0.0, rtt - wire_ms - 0.5));
      if (ms.size() >= 5) break;
    }
  }
  if (ms.empty()) return std::nullopt;
  std::sort(ms.begin(), ms.end());
  return ms[ms.size() / 2];
}

}  // namespace taugait::hardware
