#include <taugait/config/data_dir.hpp>

#include <system_error>

namespace taugait::config {

namespace fs = std::filesystem;

fs::path data_dir() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path installed = exe.parent_path().parent_path() / "share" / "taugait";
    if (fs::is_directory(installed / "configs", ec)) return installed;
  }
  return TAUGAIT_SOURCE_DIR;
}

}  // namespace taugait::config
