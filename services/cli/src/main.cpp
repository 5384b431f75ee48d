// taugait: one front end for every component, in the manner of git or ros2.
#include <spdlog/spdlog.h>
#include <CLI/CLI.hpp>

#include <exception>

#include <taugait/cli/common_options.hpp>
#include <taugait/cli/controller_cli.hpp>
#include <taugait/cli/evolution_cli.hpp>
#include <taugait/cli/experiment_cli.hpp>
#include <taugait/cli/hardware_cli.hpp>
#include <taugait/cli/logging.hpp>
#include <taugait/cli/sim_cli.hpp>
#include <taugait/cli/topic_cli.hpp>
#include <taugait/dds/shutdown.hpp>

int main(int argc, char** argv) {
  // Before any thread exists, so every thread inherits the blocked SIGINT/SIGTERM.
  taugait::dds::Shutdown::install();

  CLI::App app{"taugait: Quadratot gait learning with NEAT, HyperNEAT and tau-HyperNEAT over DDS"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "taugait 0.1.0");
  taugait::cli::CommonOptions common;
  taugait::cli::add_common_options(app, common);
  app.parse_complete_callback([&] { taugait::cli::setup_logging(common.log_level); });

  int status = 0;
  taugait::cli::add_topic_command(app, common, status);
  taugait::cli::add_sim_command(app, common, status);
  taugait::cli::add_evolution_commands(app, common, status);
  taugait::cli::add_experiment_commands(app, common, status);
  taugait::cli::add_controller_commands(app, common, status);
  taugait::cli::add_hardware_commands(app, common, status);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 1;
  }
  return status;
}
