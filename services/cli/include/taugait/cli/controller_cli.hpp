#pragma once

#include <CLI/CLI.hpp>

#include <taugait/cli/common_options.hpp>

namespace taugait::cli {

// Registers `taugait controller` and `taugait run`.
void add_controller_commands(CLI::App& app, CommonOptions& common, int& status);

}  // namespace taugait::cli
