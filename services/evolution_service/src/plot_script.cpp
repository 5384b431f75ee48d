#include <taugait/evolution_service/plot_script.hpp>

#include <spdlog/spdlog.h>

#include <cstdlib>

#include <taugait/config/data_dir.hpp>

namespace taugait::evolution_service {

namespace fs = std::filesystem;

bool run_plot_script(const std::string& script, const fs::path& dir, const fs::path& log) {
  const std::string path = (config::data_dir() / "scripts" / script).string();
  if (!fs::exists(path)) {
    spdlog::warn("cannot draw figures: {} is missing", path);
    return false;
  }
  const std::string python = fs::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
  const std::string cmd = python + " '" + path + "' '" + dir.string() + "' > '" + log.string() + "' 2>&1";
  if (std::system(cmd.c_str()) != 0) {
    spdlog::warn("drawing the figures with {} failed, see {}", script, log.string());
    return false;
  }
  return true;
}

}  // namespace taugait::evolution_service
