#pragma once

#include <CLI/CLI.hpp>

namespace taugait::cli {

// Registers `taugait security check DIR` (no DDS participant: it reads files only).
void add_security_commands(CLI::App& app, int& status);

}  // namespace taugait::cli
