#include <taugait/dds/shm_cleanup.hpp>

#include <spdlog/spdlog.h>

#include <fstream>
#include <mutex>
#include <set>
#include <system_error>

namespace taugait::dds {

namespace fs = std::filesystem;

bool is_fast_dds_shm_name(const std::string& name) {
  return name.rfind("fastrtps_", 0) == 0 || name.rfind("fast_datasharing_", 0) == 0 ||
         name.rfind("sem.fastrtps_", 0) == 0;
}

namespace {

// Every path under `dir` that some process maps or has open.
std::set<std::string> files_in_use(const fs::path& dir) {
  std::set<std::string> used;
  const std::string prefix = fs::weakly_canonical(dir).string() + "/";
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

}  // namespace

std::vector<std::string> remove_stale_shm_files(const fs::path& dir, std::chrono::seconds min_age) {
  std::vector<std::string> removed;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return removed;
  std::vector<fs::path> candidates;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    if (entry.is_regular_file(ec) && is_fast_dds_shm_name(entry.path().filename().string())) {
      candidates.push_back(entry.path());
    }
  }
  if (candidates.empty()) return removed;
  const auto used = files_in_use(dir);
  const auto now = fs::file_time_type::clock::now();
  const std::string prefix = fs::weakly_canonical(dir).string() + "/";
  for (const auto& path : candidates) {
    const std::string canonical = prefix + path.filename().string();
    if (used.count(canonical)) continue;
    std::error_code time_ec;
    const auto mtime = fs::last_write_time(path, time_ec);
    if (time_ec || now - mtime < min_age) continue;
    std::error_code rm_ec;
    if (fs::remove(path, rm_ec)) removed.push_back(path.filename().string());
  }
  if (!removed.empty())
    spdlog::info("removed {} stale Fast DDS shared-memory file(s) from {}", removed.size(), dir.string());
  return removed;
}

void remove_stale_shm_files_once() {
  static std::once_flag once;
  std::call_once(once, [] { remove_stale_shm_files(); });
}

}  // namespace taugait::dds
