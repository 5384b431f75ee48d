#pragma once

#include <CLI/CLI.hpp>

#include <taugait/cli/common_options.hpp>

namespace taugait::cli {

// Registers `taugait record` and `taugait play` (MCAP recordings of DDS topics).
void add_recording_commands(CLI::App& app, CommonOptions& common, int& status);

}  // namespace taugait::cli
