// `taugait experiment`: studies over many runs.
//   experiment paper    the seed paper's study: HyperNEAT and tau-HyperNEAT, `runs` runs each, on
//                       shared evaluation workers, resumable; then the analysis, figures and report
//   experiment analyze  recompute a study's analysis, figures and report from its run directories
//   experiment transfer the sim-to-real check: champions in the simulator and through the bridge
#pragma once

#include <CLI/CLI.hpp>

#include <taugait/cli/common_options.hpp>

namespace taugait::cli {

void add_experiment_commands(CLI::App& app, CommonOptions& common, int& status);
// `experiment transfer` (transfer_cli.cpp), registered under `experiment` by the above.
void add_transfer_command(CLI::App* experiment, CommonOptions& common, int& status);

}  // namespace taugait::cli
