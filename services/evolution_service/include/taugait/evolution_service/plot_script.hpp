// The figures of run and study directories come from the Python scripts in scripts/ (matplotlib).
#pragma once

#include <filesystem>
#include <string>

namespace taugait::evolution_service {

// Runs scripts/<script> on `dir` with Debian's interpreter, which has python3-matplotlib (a python3
// earlier on PATH may not), its output going to `log`. False (and an error naming the log) if it
// failed.
bool run_plot_script(const std::string& script, const std::filesystem::path& dir, const std::filesystem::path& log);

}  // namespace taugait::evolution_service
