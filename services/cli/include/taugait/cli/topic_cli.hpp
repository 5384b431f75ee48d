#pragma once

#include <CLI/CLI.hpp>

#include <taugait/cli/common_options.hpp>

namespace taugait::cli {

// Registers `taugait topic list | echo | hz | pub`. `status` receives the exit status.
void add_topic_command(CLI::App& app, CommonOptions& common, int& status);

}  // namespace taugait::cli
