#include <taugait/config/config_set.hpp>

#include <cstdlib>

#include <taugait/config/data_dir.hpp>

namespace taugait::config {

namespace {

std::filesystem::path default_root() {
  if (const char* d = std::getenv("TAUGAIT_CONFIG_DIR"); d && *d) return d;
  return data_dir() / "configs";
}

}  // namespace

ConfigSet::ConfigSet(const std::filesystem::path& root) : root_(root.empty() ? default_root() : root) {}

std::filesystem::path ConfigSet::neat(std::string_view name) const {
  return root_ / "neat" / (std::string(name) + ".yaml");
}

}  // namespace taugait::config
