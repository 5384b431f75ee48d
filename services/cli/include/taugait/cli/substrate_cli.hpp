#pragma once

#include <CLI/CLI.hpp>

namespace taugait::cli {

// Registers `taugait substrate generate`.
void add_substrate_commands(CLI::App& app, int& status);

}  // namespace taugait::cli
