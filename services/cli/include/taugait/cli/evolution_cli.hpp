#pragma once

#include <CLI/CLI.hpp>

#include <taugait/cli/common_options.hpp>

namespace taugait::cli {

// Registers `taugait worker`, `taugait evolution` and `taugait evolve`.
void add_evolution_commands(CLI::App& app, CommonOptions& common, int& status);

}  // namespace taugait::cli
