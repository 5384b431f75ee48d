#include <taugait/cli/controller_cli.hpp>

#include <spdlog/spdlog.h>

#include <taugait/cli/child.hpp>
#include <taugait/controller/controller_node.hpp>
#include <taugait/dds/shutdown.hpp>

namespace taugait::cli {

void add_controller_commands(CLI::App& app, CommonOptions& common, int& status) {
  auto co = std::make_shared<controller::ControllerOptions>();
  auto* c =
      app.add_subcommand("controller", "The substrate controller: a genome driving rt/taugait/joint_command at 160 Hz");
  c->add_option("--genome", co->genome_file, "Genome file (e.g. a run's champion.genome.yaml)")
      ->check(CLI::ExistingFile);
  c->add_option("--follow", co->follow, "Also take genomes from rt/taugait/champion or rt/taugait/genome")
      ->transform(
          CLI::CheckedTransformer(std::map<std::string, controller::Follow>{{"none", controller::Follow::none},
                                                                            {"champion", controller::Follow::champion},
                                                                            {"genome", controller::Follow::genome}}))
      ->default_str("none");
  c->add_flag("--lockstep", co->lockstep, "Tick once per fresh joint state instead of on the 160 Hz clock");
  auto hold_zero = std::make_shared<bool>(false);
  c->add_flag("--hold-zero", *hold_zero,
              "Without a genome: hold the zero pose at 160 Hz (until one comes by --follow)");
  c->add_option("--ticks", co->ticks, "Stop after this many ticks (0 = never)")->check(CLI::NonNegativeNumber);
  c->add_option("--config-dir", co->config_dir, "Robot, sim and substrate configs")->check(CLI::ExistingDirectory);
  c->callback([&, co, hold_zero] {
    // Without a genome the controller publishes the zero pose at 160 Hz: only when asked to.
    if (co->genome_file.empty() && co->follow == controller::Follow::none && !*hold_zero) {
      throw CLI::ValidationError("controller",
                                 "give a genome: --genome FILE and/or --follow champion|genome (or --hold-zero to "
                                 "hold the zero pose)");
    }
    status = controller::run_controller(common.dds, *co);
  });

  auto ro = std::make_shared<controller::ReplayOptions>();
  auto* r = app.add_subcommand("run", "Replay a genome on the simulator over DDS and print its fitness parts");
  r->add_option("genome", ro->genome_file, "Genome file (e.g. runs/<run>/champion.genome.yaml)")
      ->required()
      ->check(CLI::ExistingFile);
  r->add_flag("--lockstep", ro->lockstep, "Lock-step with the simulator (deterministic) instead of real time");
  r->add_option("--csv", ro->csv, "Write the commanded and measured joint signals here");
  r->add_option("--result", ro->result_file,
                "Write the score here as JSON once the trial has finished (what a program should read)");
  r->add_option("--config-dir", ro->config_dir, "Robot, sim and substrate configs")->check(CLI::ExistingDirectory);
  r->add_flag("!--no-sim", ro->start_simulator, "Use an already running `taugait sim` instead of starting one");
  auto view_port = std::make_shared<int>(-1);
  r->add_option("--view", *view_port,
                "Also serve `taugait view` on this port (8080 if none given) and keep it open after the trial, "
                "until Ctrl-C")
      ->expected(0, 1)
      ->default_str("8080")
      ->check(CLI::Range(1, 65535));
  auto record = std::make_shared<std::string>();
  r->add_option("--record", *record, "Record the trial's topics to this MCAP file (as `taugait record`)");
  r->callback([&, ro, view_port, record] {
    if (*view_port > 0 && ro->lockstep)
      throw CLI::ValidationError("--view",
                                 "a lock-step trial is over before a page connects: watch a real-time run "
                                 "(no --lockstep), or write --csv and open it with `taugait view --replay`");
    SessionView view(common.dds, *view_port);
    SessionRecording recording(common.dds, *record);
    status = controller::run_replay(common.dds, *ro);
    if (*view_port > 0 && view.running() && !dds::Shutdown::install().requested()) {
      spdlog::info("the trial is over; the view stays on http://127.0.0.1:{}/ until Ctrl-C", *view_port);
      while (view.running() && !dds::Shutdown::install().wait_for(std::chrono::milliseconds(500))) {
      }
    }
  });
}

}  // namespace taugait::cli
