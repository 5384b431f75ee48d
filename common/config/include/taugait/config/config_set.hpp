// The config files of one set-up, under one directory: the repository's configs/ (or the installed
// share/taugait/configs), a study's own copy, or whatever TAUGAIT_CONFIG_DIR names. Each file is
// asked for by what it is, so its place in the tree is spelled here only.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

namespace taugait::config {

// The files' places relative to a config directory.
namespace config_file {
inline constexpr std::string_view robot_urdf = "robot/quadratot.urdf";
inline constexpr std::string_view servo = "robot/ax12a.yaml";
inline constexpr std::string_view physics = "sim/bullet.yaml";
inline constexpr std::string_view trial = "sim/trial.yaml";
inline constexpr std::string_view substrate = "substrate/quadratot.yaml";
inline constexpr std::string_view hardware = "hardware/quadratot.yaml";
}  // namespace config_file

class ConfigSet {
 public:
  // `root` "" means the default: TAUGAIT_CONFIG_DIR when set and not empty, else data_dir()/configs.
  explicit ConfigSet(const std::filesystem::path& root = {});

  const std::filesystem::path& root() const { return root_; }
  std::filesystem::path robot_urdf() const { return file(config_file::robot_urdf); }
  std::filesystem::path servo() const { return file(config_file::servo); }
  std::filesystem::path physics() const { return file(config_file::physics); }
  std::filesystem::path trial() const { return file(config_file::trial); }
  std::filesystem::path substrate() const { return file(config_file::substrate); }
  std::filesystem::path hardware() const { return file(config_file::hardware); }
  // neat/<name>.yaml: the NEAT parameter sets (paper: Table 1).
  std::filesystem::path neat(std::string_view name = "paper") const;
  // Any file of the set by its relative place (e.g. one of config_file's).
  std::filesystem::path file(std::string_view relative) const { return root_ / relative; }

 private:
  std::filesystem::path root_;
};

}  // namespace taugait::config
