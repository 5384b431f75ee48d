// A trial's recorded signals as CSV (`taugait run --csv`, the study's signal files): one row per
// control tick, columns time, command_<joint>..., position_<joint>..., base_x, base_y, base_z,
// base_qx, base_qy, base_qz, base_qw (the root link's pose in the world; quaternion x, y, z, w).
// Numbers are printed shortest-exact, so reading a file back gives the same doubles.
#pragma once

#include <filesystem>
#include <iosfwd>
#include <string>
#include <vector>

#include <taugait/sim/trial.hpp>

namespace taugait::sim {

// `joint_names`: the robot's joint names, in servo order.
void write_signals_csv(std::ostream& out, const TrialSignals& signals, const std::vector<std::string>& joint_names);

// Reads what write_signals_csv wrote. time and position_<joint> for every joint are required;
// command_<joint> columns (all or none), the base position and the base quaternion are optional
// (a file from before the quaternion was recorded reads with orientation {0, 0, 0, 1}, and
// `has_orientation` false). Throws std::invalid_argument naming the file, line and column.
struct SignalsFile {
  TrialSignals signals;
  bool has_command = false, has_base = false, has_orientation = false;
};
SignalsFile read_signals_csv(const std::filesystem::path& file, const std::vector<std::string>& joint_names);

}  // namespace taugait::sim
