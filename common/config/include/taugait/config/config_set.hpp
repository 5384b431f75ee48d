// The config files of one set-up, under one directory: the repository's configs/ (or the installed
// share/taugait/configs), a study's own copy, or whatever TAUGAIT_CONFIG_DIR names. Each file is
// asked for by what it is, so its place in the tree is spelled here only.
//
// A robot is data: robots/<name>/ holds its URDF, servo table (the hardware config), substrate
// layout and fitness legs (robot_file). The set-up picks one robot by name (`--robot`,
// TAUGAIT_ROBOT, default "quadratot"). The Quadratot's files also have the places they had before
// robots/ existed (config_file), which every study's copy of its configs uses: a set without
// robots/quadratot/ reads them there.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace taugait::config {

// The files' places relative to a config directory; robot_urdf, substrate and hardware are the
// Quadratot's places before robots/ (and its places in a set without robots/quadratot/).
namespace config_file {
inline constexpr std::string_view robot_urdf = "robot/quadratot.urdf";
inline constexpr std::string_view servo = "robot/ax12a.yaml";
inline constexpr std::string_view physics = "sim/bullet.yaml";
inline constexpr std::string_view trial = "sim/trial.yaml";
inline constexpr std::string_view substrate = "substrate/quadratot.yaml";
inline constexpr std::string_view hardware = "hardware/quadratot.yaml";
inline constexpr std::string_view robots = "robots";
}  // namespace config_file

// A robot's files, relative to robots/<name>/.
namespace robot_file {
inline constexpr std::string_view urdf = "robot.urdf";
inline constexpr std::string_view hardware = "hardware.yaml";  // the servo table: ids, offsets, limits, crouch
inline constexpr std::string_view substrate = "substrate.yaml";
inline constexpr std::string_view legs = "legs.yaml";  // `legs:` for F_m, in place of trial.yaml's
}  // namespace robot_file

inline constexpr std::string_view kDefaultRobot = "quadratot";

class ConfigSet {
 public:
  // `root` "" means the default: TAUGAIT_CONFIG_DIR when set and not empty, else data_dir()/configs.
  // `robot` "" means TAUGAIT_ROBOT when set and not empty, else kDefaultRobot. BadInput for a name
  // that is not lower-case letters, digits, '-' and '_', and for a robot other than the Quadratot
  // that root/robots/ does not hold (naming those it holds).
  explicit ConfigSet(const std::filesystem::path& root = {}, std::string robot = {});

  const std::filesystem::path& root() const { return root_; }
  const std::string& robot() const { return robot_; }
  // Whether the robot's files are in robots/<robot>/ (else the Quadratot's places before robots/).
  bool robot_has_own_dir() const { return own_dir_; }

  std::filesystem::path robot_urdf() const { return file(robot_relative(robot_file::urdf)); }
  std::filesystem::path servo() const { return file(config_file::servo); }
  std::filesystem::path physics() const { return file(config_file::physics); }
  std::filesystem::path trial() const { return file(config_file::trial); }
  std::filesystem::path substrate() const { return file(robot_relative(robot_file::substrate)); }
  std::filesystem::path hardware() const { return file(robot_relative(robot_file::hardware)); }
  // robots/<robot>/legs.yaml when the robot has its own directory and that file; "" otherwise
  // (the trial's legs are then trial.yaml's).
  std::filesystem::path legs() const;
  // The place of one of the robot's files (robot_file's) relative to root.
  std::string robot_relative(std::string_view robot_file) const;
  // The files a set-up's fingerprint covers, relative to root, in a fixed order: the robot's URDF,
  // the servo model, physics, trial, the robot's substrate, and its legs file when it has one.
  std::vector<std::string> setup_files() const;
  // neat/<name>.yaml: the NEAT parameter sets (paper: Table 1).
  std::filesystem::path neat(std::string_view name = "paper") const;
  // Any file of the set by its relative place (e.g. one of config_file's).
  std::filesystem::path file(std::string_view relative) const { return root_ / relative; }

 private:
  std::filesystem::path root_;
  std::string robot_;
  bool own_dir_ = false;
};

}  // namespace taugait::config
