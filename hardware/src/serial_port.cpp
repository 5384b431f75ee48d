#include <taugait/hardware/serial_port.hpp>

#include <fcntl.h>
#include <poll.h>
#include <sys/file.h>
#include <sys/ioctl.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <system_error>

namespace taugait::hardware {

namespace {
[[noreturn]] void fail(const std::string& what, const std::string& path) {
  throw SerialError(what + " '" + path + "': " + std::generic_category().message(errno));
}

speed_t speed_of(unsigned baud) {
  switch (baud) {
    case 9600: return B9600;
    case 19200: return B19200;
    case 57600: return B57600;
    case 115200: return B115200;
    case 230400: return B230400;
    case 500000: return B500000;
    case 1000000: return B1000000;
    case 2000000: return B2000000;
    case 3000000: return B3000000;
    case 4000000: return B4000000;
    default: throw SerialError("unsupported baud rate " + std::to_string(baud) + " (" + supported_bauds_text() + ")");
  }
}
}  // namespace

const std::vector<unsigned>& supported_bauds() {
  static const std::vector<unsigned> bauds{9600,   19200,   57600,   115200,  230400,
                                           500000, 1000000, 2000000, 3000000, 4000000};
  return bauds;
}

unsigned line_baud(int fd) {
  termios t{};
  if (tcgetattr(fd, &t) != 0) return 0;
  const speed_t s = cfgetospeed(&t);
  for (unsigned b : supported_bauds())
    if (speed_of(b) == s) return b;
  return 0;
}

std::string supported_bauds_text() {
  std::string t;
  for (unsigned b : supported_bauds()) t += (t.empty() ? "" : ", ") + std::to_string(b);
  return t;
}

SerialPort::SerialPort(const std::string& path, unsigned baud) : path_(path), baud_(baud) {
  fd_ = ::open(path.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (fd_ < 0) fail("cannot open serial port", path);
  // One bus, one master: a second bridge on the same port would interleave packets. The flock is
  // released by the kernel when the holder dies; TIOCEXCL also refuses other non-root openers.
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const int err = errno;
    ::close(fd_);
    fd_ = -1;
    if (err == EWOULDBLOCK) throw SerialError("serial port '" + path + "' is in use by another process (a bridge?)");
    errno = err;
    fail("cannot lock serial port", path);
  }
  termios t{};
  if (tcgetattr(fd_, &t) != 0) {
    ::close(fd_);
    fail("not a serial port", path);
  }
  cfmakeraw(&t);  // raw: no echo, no line discipline, 8 bits
  t.c_cflag |= CLOCAL | CREAD;
  t.c_cflag &= ~(CSTOPB | PARENB | CRTSCTS);  // 8N1, no flow control
  t.c_cc[VMIN] = 0;
  t.c_cc[VTIME] = 0;  // our own timeouts, through poll()
  cfsetispeed(&t, speed_of(baud));
  cfsetospeed(&t, speed_of(baud));
  if (tcsetattr(fd_, TCSANOW, &t) != 0) {
    ::close(fd_);
    fail("cannot configure serial port", path);
  }
  tcflush(fd_, TCIOFLUSH);
  ::ioctl(fd_, TIOCEXCL);  // best effort: a pty or an unprivileged user may not have it
}

SerialPort::~SerialPort() {
  if (fd_ >= 0) ::close(fd_);
}

void SerialPort::write_all(std::span<const std::uint8_t> bytes) {
  // A device that stops taking data (its buffer full) must not hang the bus thread: the bytes get
  // four times their time on the wire (10 bits each), plus 20 ms, and then the write fails.
  const auto wire =
      std::chrono::microseconds(static_cast<long long>(1e6 * 10.0 * static_cast<double>(bytes.size()) / baud_));
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(20) + 4 * wire;
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd_, bytes.data() + done, bytes.size() - done);
    if (n > 0) {
      done += static_cast<std::size_t>(n);
    } else if (n < 0 && errno == EAGAIN) {
      if (std::chrono::steady_clock::now() > deadline) {
        tcflush(fd_, TCOFLUSH);
        throw SerialError("serial port '" + path_ + "' takes no data: " + std::to_string(bytes.size() - done) + " of " +
                          std::to_string(bytes.size()) + " bytes not written in time");
      }
      pollfd p{fd_, POLLOUT, 0};
      ::poll(&p, 1, 5);
    } else {
      fail("cannot write to", path_);
    }
  }
}

std::vector<std::uint8_t> SerialPort::read_some(std::chrono::microseconds timeout) {
  std::vector<std::uint8_t> out;
  pollfd p{fd_, POLLIN, 0};
  timespec ts{static_cast<time_t>(timeout.count() / 1000000), static_cast<long>(timeout.count() % 1000000) * 1000};
  const int r = ::ppoll(&p, 1, &ts, nullptr);
  if (r < 0) fail("cannot wait on", path_);
  if (r == 0) return out;
  if (p.revents & (POLLHUP | POLLERR | POLLNVAL)) {
    errno = EIO;
    fail("serial port went away:", path_);
  }
  std::uint8_t buf[512];
  const ssize_t n = ::read(fd_, buf, sizeof buf);
  if (n < 0 && errno != EAGAIN) fail("cannot read from", path_);
  if (n > 0) out.assign(buf, buf + n);
  return out;
}

void SerialPort::flush_input() {
  tcflush(fd_, TCIFLUSH);
}

PseudoTerminal::PseudoTerminal() {
  master_ = posix_openpt(O_RDWR | O_NOCTTY | O_CLOEXEC);
  if (master_ < 0 || grantpt(master_) != 0 || unlockpt(master_) != 0)
    fail("cannot make a pseudo-terminal", "/dev/ptmx");
  char name[128];
  if (ptsname_r(master_, name, sizeof name) != 0) fail("cannot name the pseudo-terminal", "/dev/ptmx");
  slave_ = name;
  // The master side raw as well, so bytes pass through untouched.
  termios t{};
  tcgetattr(master_, &t);
  cfmakeraw(&t);
  tcsetattr(master_, TCSANOW, &t);
  fcntl(master_, F_SETFL, fcntl(master_, F_GETFL) | O_NONBLOCK);
}

PseudoTerminal::~PseudoTerminal() {
  if (master_ >= 0) ::close(master_);
}

}  // namespace taugait::hardware
