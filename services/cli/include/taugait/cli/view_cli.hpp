// `taugait view`: the robot in 3D and live plots in the browser.
#pragma once

#include <CLI/CLI.hpp>

#include <taugait/cli/common_options.hpp>

namespace taugait::cli {

void add_view_command(CLI::App& app, CommonOptions& common, int& status);

}  // namespace taugait::cli
