#include <taugait/config/data_dir.hpp>

#include <dlfcn.h>

#include <system_error>

namespace taugait::config {

namespace fs = std::filesystem;

namespace {

// <prefix>/share/taugait for the first ancestor of `file` (up to `levels` up) that has one.
fs::path installed_beside(const fs::path& file, int levels) {
  std::error_code ec;
  fs::path dir = file.parent_path();
  for (int i = 0; i < levels && !dir.empty() && dir != dir.root_path(); ++i, dir = dir.parent_path()) {
    fs::path installed = dir.parent_path() / "share" / "taugait";
    if (fs::is_directory(installed / "configs", ec)) return installed;
  }
  return {};
}

}  // namespace

fs::path data_dir() {
  std::error_code ec;
  // The binary: <prefix>/bin/taugait.
  if (const fs::path exe = fs::read_symlink("/proc/self/exe", ec); !ec) {
    fs::path installed = exe.parent_path().parent_path() / "share" / "taugait";
    if (fs::is_directory(installed / "configs", ec)) return installed;
  }
  // A shared object holding this code (the Python module:
  // <prefix>/lib/python3.X/dist-packages/taugait/_taugait.so).
  Dl_info info{};
  if (dladdr(reinterpret_cast<void*>(&data_dir), &info) != 0 && info.dli_fname) {
    if (fs::path found = installed_beside(fs::absolute(info.dli_fname, ec), 5); !found.empty()) return found;
  }
  return TAUGAIT_SOURCE_DIR;
}

}  // namespace taugait::config
