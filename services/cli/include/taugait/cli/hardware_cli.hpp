#pragma once

#include <CLI/CLI.hpp>

#include <taugait/cli/common_options.hpp>

namespace taugait::cli {

// Registers `taugait bridge` and `taugait emulator` (the virtual AX-12A bus on a pseudo-terminal).
void add_hardware_commands(CLI::App& app, CommonOptions& common, int& status);
// Registers `taugait bus scan|set-id|set-baud|calibrate|monitor` (no DDS: serial only).
void add_bus_commands(CLI::App& app, int& status);

}  // namespace taugait::cli
