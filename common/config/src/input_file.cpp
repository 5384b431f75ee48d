#include <taugait/config/input_file.hpp>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <system_error>

namespace taugait::config {

namespace {

std::string kind_of(mode_t mode) {
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

// Opens without blocking (a FIFO with no writer would block open() itself) and checks the kind.
int open_regular(const std::filesystem::path& path, const std::string& what, std::string& error) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY);
  if (fd < 0) {
    error = "cannot read " + what + " '" + path.string() + "': " + std::generic_category().message(errno);
    return -1;
  }
  struct stat st {};
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    error = what + " '" + path.string() + "' is " + (S_ISREG(st.st_mode) ? "unreadable" : kind_of(st.st_mode)) +
            ", not a regular file";
    ::close(fd);
    return -1;
  }
  return fd;
}

std::string too_big(const std::filesystem::path& path, const std::string& what, std::size_t max_bytes) {
  return what + " '" + path.string() + "' is larger than " + std::to_string(max_bytes >> 20) +
         " MiB, more than such a file can hold";
}

}  // namespace

std::string read_input_file(const std::filesystem::path& path, std::size_t max_bytes, const std::string& what,
                            std::string& error) {
  error.clear();
  const int fd = open_regular(path, what, error);
  if (fd < 0) return "";
  struct stat st {};
  ::fstat(fd, &st);
  if (static_cast<std::uintmax_t>(st.st_size) > max_bytes) {
    ::close(fd);
    error = too_big(path, what, max_bytes);
    return "";
  }
  std::string text;
  text.reserve(static_cast<std::size_t>(st.st_size));
  char buf[65536];
  for (;;) {
    const ssize_t n = ::read(fd, buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      error = "cannot read " + what + " '" + path.string() + "': " + std::generic_category().message(errno);
      text.clear();
      break;
    }
    if (n == 0) break;
    if (text.size() + static_cast<std::size_t>(n) > max_bytes) {  // it grew while being read
      error = too_big(path, what, max_bytes);
      text.clear();
      break;
    }
    text.append(buf, static_cast<std::size_t>(n));
  }
  ::close(fd);
  return text;
}

std::string regular_file_problem(const std::filesystem::path& path, const std::string& what) {
  std::string error;
  const int fd = open_regular(path, what, error);
  if (fd >= 0) ::close(fd);
  return error;
}

}  // namespace taugait::config
