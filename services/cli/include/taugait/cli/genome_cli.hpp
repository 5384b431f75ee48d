#pragma once

#include <CLI/CLI.hpp>

namespace taugait::cli {

// Registers `taugait genome draw`.
void add_genome_commands(CLI::App& app, int& status);

}  // namespace taugait::cli
