#pragma once

#include <CLI/CLI.hpp>

#include <taugait/cli/common_options.hpp>

namespace taugait::cli {

// Registers `taugait emulator` (the virtual AX-12A bus on a pseudo-terminal).
void add_hardware_commands(CLI::App& app, CommonOptions& common, int& status);

}  // namespace taugait::cli
