#include <taugait/dds/shm_cleanup.hpp>

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <spdlog/spdlog.h>

#include <fstream>
#include <mutex>
#include <set>
#include <sstream>
#include <system_error>

namespace taugait::dds {

namespace fs = std::filesystem;

bool is_fast_dds_shm_name(const std::string& name) {
  return name.rfind("fastrtps_", 0) == 0 || name.rfind("fast_datasharing_", 0) == 0 ||
         name.rfind("sem.fastrtps_", 0) == 0;
}

bool in_initial_pid_namespace() {
  std::ifstream status("/proc/self/status");
  for (std::string line; std::getline(status, line);) {
    if (line.rfind("NSpid:", 0) != 0) continue;
    std::istringstream fields(line.substr(6));
    int n = 0;
    for (std::string pid; fields >> pid;) ++n;
    return n == 1;
  }
  return false;  // cannot tell: assume not
}

namespace {

// Every path under `dir` that some process maps or has open.
std::set<std::string> files_in_use(const std::string& prefix) {
  std::set<std::string> used;
  std::error_code ec;
  for (const auto& proc : fs::directory_iterator("/proc", ec)) {
    const std::string pid = proc.path().filename().string();
    if (pid.empty() || pid.find_first_not_of("0123456789") != std::string::npos) continue;
    std::ifstream maps(proc.path() / "maps");
    for (std::string line; std::getline(maps, line);) {
      const auto pos = line.find(prefix);
      if (pos == std::string::npos) continue;
      std::string path = line.substr(pos);
      if (auto del = path.find(" (deleted)"); del != std::string::npos) path.resize(del);
      used.insert(path);
    }
    std::error_code fd_ec;
    for (const auto& fd : fs::directory_iterator(proc.path() / "fd", fd_ec)) {
      std::error_code link_ec;
      const fs::path target = fs::read_symlink(fd.path(), link_ec);
      if (!link_ec && target.string().rfind(prefix, 0) == 0) used.insert(target.string());
    }
  }
  return used;
}

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

// Whether nobody holds the lock file's flock (then its owner is dead). Opening it must not
// create it, and taking the lock for the test must not disturb a live owner: a held lock just
// makes flock fail.
bool lock_is_free(const fs::path& lock) {
  const int fd = ::open(lock.c_str(), O_RDONLY | O_CLOEXEC | O_NOFOLLOW);
  if (fd < 0) return false;
  const bool free = ::flock(fd, LOCK_EX | LOCK_NB) == 0;
  ::close(fd);  // releases the test lock, if taken
  return free;
}

bool old_enough(const fs::path& p, std::chrono::seconds min_age) {
  std::error_code ec;
  const auto mtime = fs::last_write_time(p, ec);
  return !ec && fs::file_time_type::clock::now() - mtime >= min_age;
}

bool mine(const fs::path& p) {
  struct stat st {};
  return ::lstat(p.c_str(), &st) == 0 && S_ISREG(st.st_mode) && st.st_uid == ::geteuid();
}

}  // namespace

std::vector<std::string> remove_stale_shm_files(const fs::path& dir, const ShmCleanupRules& rules) {
  std::vector<std::string> removed;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return removed;
  std::set<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename().string();
    if (entry.is_regular_file(ec) && is_fast_dds_shm_name(name)) names.insert(name);
  }
  if (names.empty()) return removed;
  auto remove = [&](const std::string& name) {
    std::error_code rm_ec;
    if (names.erase(name) && fs::remove(dir / name, rm_ec)) removed.push_back(name);
  };
  // 1. Lock-proven: <base>_el or <base>_sl whose flock is free.
  std::set<std::string> locked_bases;
  for (const std::string& name : std::set<std::string>(names)) {
    if (!ends_with(name, "_el") && !ends_with(name, "_sl")) continue;
    const std::string base = name.substr(0, name.size() - 3);
    if (!old_enough(dir / name, rules.min_age) || !lock_is_free(dir / name)) {
      locked_bases.insert(base);
      continue;
    }
    remove(base);
    remove(name);
    if (base.rfind("fastrtps_port", 0) == 0) remove("sem." + base + "_mutex");
  }
  // 2. Lockless files: only where every process is visible.
  if (rules.all_processes_visible && !names.empty()) {
    const std::string prefix = fs::weakly_canonical(dir).string() + "/";
    const auto used = files_in_use(prefix);
    for (const std::string& name : std::set<std::string>(names)) {
      if (ends_with(name, "_el") || ends_with(name, "_sl") || locked_bases.count(name)) continue;
      // A port's mutex belongs to its port: it goes with it, not on its own, while the port lives.
      if (name.rfind("sem.", 0) == 0 && ends_with(name, "_mutex") &&
          (locked_bases.count(name.substr(4, name.size() - 10)) || names.count(name.substr(4, name.size() - 10))))
        continue;
      const fs::path p = dir / name;
      if (used.count(prefix + name) || !mine(p) || !old_enough(p, rules.min_age)) continue;
      remove(name);
    }
  }
  if (!removed.empty())
    spdlog::info("removed {} dead Fast DDS shared-memory file(s) from {}", removed.size(), dir.string());
  return removed;
}

std::vector<std::string> remove_stale_shm_files(const fs::path& dir) {
  ShmCleanupRules rules;
  rules.all_processes_visible = in_initial_pid_namespace();
  return remove_stale_shm_files(dir, rules);
}

void remove_stale_shm_files_once() {
  static std::once_flag once;
  std::call_once(once, [] { remove_stale_shm_files(); });
}

}  // namespace taugait::dds
