#pragma once

#include <CLI/CLI.hpp>

#include <taugait/cli/common_options.hpp>

namespace taugait::cli {

// Registers `taugait sim`.
void add_sim_command(CLI::App& app, CommonOptions& common, int& status);

}  // namespace taugait::cli
