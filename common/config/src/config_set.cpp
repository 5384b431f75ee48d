#include <taugait/config/config_set.hpp>

#include <algorithm>
#include <cstdlib>
#include <set>
#include <system_error>

#include <taugait/config/data_dir.hpp>
#include <taugait/errors/errors.hpp>

namespace taugait::config {

namespace fs = std::filesystem;

namespace {

fs::path default_root() {
  if (const char* d = std::getenv("TAUGAIT_CONFIG_DIR"); d && *d) return d;
  return data_dir() / "configs";
}

std::string default_robot() {
  if (const char* r = std::getenv("TAUGAIT_ROBOT"); r && *r) return r;
  return std::string(kDefaultRobot);
}

bool is_robot_name(const std::string& name) {
  return !name.empty() && name.size() <= 64 && std::all_of(name.begin(), name.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '-' || c == '_';
  });
}

std::string robots_in(const fs::path& dir) {
  std::set<std::string> names{std::string(kDefaultRobot)};
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec))
    if (it->is_directory(ec)) names.insert(it->path().filename().string());
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

}  // namespace

ConfigSet::ConfigSet(const fs::path& root, std::string robot)
    : root_(root.empty() ? default_root() : root), robot_(robot.empty() ? default_robot() : std::move(robot)) {
  if (!is_robot_name(robot_))
    throw BadInput("robot '" + robot_ + "' is not a robot's name (lower-case letters, digits, '-' and '_')");
  std::error_code ec;
  own_dir_ = fs::is_directory(root_ / config_file::robots / robot_, ec);
  if (!own_dir_ && robot_ != kDefaultRobot)
    throw BadInput("no robot '" + robot_ + "' in " + root_.string() + ": " +
                   (root_ / config_file::robots / robot_).string() +
                   " is not a directory (robots here: " + robots_in(root_ / config_file::robots) + ")");
}

std::string ConfigSet::robot_relative(std::string_view robot_file) const {
  if (own_dir_) return (fs::path(config_file::robots) / robot_ / robot_file).string();
  if (robot_file == robot_file::urdf) return std::string(config_file::robot_urdf);
  if (robot_file == robot_file::substrate) return std::string(config_file::substrate);
  if (robot_file == robot_file::hardware) return std::string(config_file::hardware);
  return {};  // legs: trial.yaml's
}

fs::path ConfigSet::legs() const {
  const std::string relative = robot_relative(robot_file::legs);
  std::error_code ec;
  if (relative.empty() || !fs::exists(file(relative), ec)) return {};
  return file(relative);
}

std::vector<std::string> ConfigSet::setup_files() const {
  std::vector<std::string> files{robot_relative(robot_file::urdf), std::string(config_file::servo),
                                 std::string(config_file::physics), std::string(config_file::trial),
                                 robot_relative(robot_file::substrate)};
  if (!legs().empty()) files.push_back(robot_relative(robot_file::legs));
  return files;
}

fs::path ConfigSet::neat(std::string_view name) const {
  return root_ / "neat" / (std::string(name) + ".yaml");
}

}  // namespace taugait::config
