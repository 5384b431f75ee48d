// taugait: one front end for every component, in the manner of git or ros2.
#include <spdlog/spdlog.h>
#include <CLI/CLI.hpp>

#include <sys/prctl.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

#include <taugait/build_info/build_info.hpp>
#include <taugait/cli/common_options.hpp>
#include <taugait/cli/controller_cli.hpp>
#include <taugait/cli/evolution_cli.hpp>
#include <taugait/cli/experiment_cli.hpp>
#include <taugait/cli/genome_cli.hpp>
#include <taugait/cli/hardware_cli.hpp>
#include <taugait/cli/logging.hpp>
#include <taugait/cli/recording_cli.hpp>
#include <taugait/cli/security_cli.hpp>
#include <taugait/cli/sim_cli.hpp>
#include <taugait/cli/substrate_cli.hpp>
#include <taugait/cli/topic_cli.hpp>
#include <taugait/cli/view_cli.hpp>
#include <taugait/dds/shutdown.hpp>
#include <taugait/errors/errors.hpp>

namespace {

// Children die with their parent. Every taugait process that starts others (evolve, experiment,
// run) starts them from its main thread, and they inherit TAUGAIT_PARENT_PID from it: a child
// asks the kernel for SIGTERM when that parent dies (even by SIGKILL) — a clean shutdown, since
// SIGTERM is handled — and leaves at once if the parent is already gone. Then it names itself
// the parent of its own children.
// Whether `pid` is a process that has not ended (a zombie has: its parent has not reaped it yet).
bool living(pid_t pid) {
  std::FILE* f = std::fopen(("/proc/" + std::to_string(pid) + "/stat").c_str(), "r");
  if (!f) return false;
  char state = 'X';
  const int read = std::fscanf(f, "%*d (%*[^)]) %c", &state);
  std::fclose(f);
  return read == 1 && state != 'Z' && state != 'X';
}

// A TAUGAIT_PARENT_PID that names a living process other than the parent is not ours (exported
// by hand, or inherited through a shell): it is ignored with a warning instead of ending everything.
void die_with_parent() {
  if (const char* p = std::getenv("TAUGAIT_PARENT_PID"); p && *p) {
    char* end = nullptr;
    const long parent = std::strtol(p, &end, 10);
    if (*end != '\0' || parent <= 1) {
      std::fprintf(stderr, "taugait: ignoring TAUGAIT_PARENT_PID='%s' (not a process id)\n", p);
    } else if (getppid() == static_cast<pid_t>(parent)) {
      prctl(PR_SET_PDEATHSIG, SIGTERM);
      if (getppid() != static_cast<pid_t>(parent)) std::_Exit(1);  // the parent died just now
    } else if (living(static_cast<pid_t>(parent))) {
      std::fprintf(stderr,
                   "taugait: ignoring TAUGAIT_PARENT_PID=%ld: that process is not this one's parent (%ld); "
                   "unset it\n",
                   parent, static_cast<long>(getppid()));
    } else {
      std::fprintf(stderr, "taugait: the taugait process that started this one (pid %ld) is gone; not starting\n",
                   parent);
      std::_Exit(1);  // orphaned before the link was made
    }
  }
  // main() calls this before any thread exists, so no getenv() can race it.
  setenv("TAUGAIT_PARENT_PID", std::to_string(getpid()).c_str(), 1);  // NOLINT(concurrency-mt-unsafe)
}

// The command line built and parsed, and the command run.
int run(int argc, char** argv) {
  CLI::App app{"taugait: Quadratot gait learning with NEAT, HyperNEAT and tau-HyperNEAT over DDS"};
  app.require_subcommand(1);
  // The common options (--robot, --domain, ...) may follow the command: `taugait evolve --robot hexapod`.
  // Set before the commands are added, so every command and its own commands inherit it.
  app.fallthrough();
  app.set_version_flag("--version", "taugait " + std::string(taugait::build_info::version()) + " (source commit " +
                                        std::string(taugait::build_info::commit()) + ")");
  taugait::cli::CommonOptions common;
  try {
    taugait::cli::add_common_options(app, common);  // reads TAUGAIT_* from the environment
  } catch (const std::exception& e) {
    std::fprintf(stderr, "taugait: %s\n", e.what());
    return taugait::kExitBadInput;
  }
  app.parse_complete_callback([&] {
    taugait::cli::setup_logging(common.log_level);
    // Before any command runs (no thread reads the environment yet); the processes it starts inherit it.
    if (!common.robot.empty()) setenv("TAUGAIT_ROBOT", common.robot.c_str(), 1);  // NOLINT(concurrency-mt-unsafe)
  });

  int status = 0;
  taugait::cli::add_topic_command(app, common, status);
  taugait::cli::add_recording_commands(app, common, status);
  taugait::cli::add_genome_commands(app, status);
  taugait::cli::add_substrate_commands(app, status);
  taugait::cli::add_sim_command(app, common, status);
  taugait::cli::add_evolution_commands(app, common, status);
  taugait::cli::add_experiment_commands(app, common, status);
  taugait::cli::add_controller_commands(app, common, status);
  taugait::cli::add_hardware_commands(app, common, status);
  taugait::cli::add_view_command(app, common, status);
  taugait::cli::add_bus_commands(app, status);
  taugait::cli::add_security_commands(app, common, status);
  taugait::cli::add_number_checks(app);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const taugait::dds::ShutdownRequested&) {
    return taugait::kExitInterrupted;
  } catch (const std::exception& e) {
    // The one place an error becomes an exit status (taugait/errors: BadInput 2, Unavailable 3).
    spdlog::error("{}", e.what());
    return taugait::exit_status_of(e);
  }
  return status;
}

}  // namespace

int main(int argc, char** argv) {
  die_with_parent();
  // Before any thread exists, so every thread inherits the blocked SIGINT/SIGTERM.
  taugait::dds::Shutdown::install();
  try {
    return run(argc, argv);
  } catch (const std::exception& e) {  // building the command line itself failed (e.g. out of memory)
    std::fprintf(stderr, "taugait: %s\n", e.what());
  } catch (...) {
    std::fprintf(stderr, "taugait: an unknown error\n");
  }
  return taugait::kExitFailure;
}
