// `taugait experiment transfer DIR`: the sim-to-real check. Each champion of a study is replayed
// twice: in the simulator (lock-step), and in real time through controller -> `taugait bridge` ->
// nine AX-12A on the emulator's pseudo-terminal (optionally behind an emulated USB latency), with
// the bridge's own start-up and ramp done before the trial starts. Then the joint signals are
// compared (experiment/transfer.hpp) and written to DIR/transfer/ as transfer.csv and transfer.md.
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <stdexcept>
#include <thread>

#include <taugait/cli/child.hpp>
#include <taugait/cli/experiment_cli.hpp>
#include <taugait/dds/shutdown.hpp>
#include <taugait/errors/errors.hpp>
#include <taugait/experiment/study.hpp>
#include <taugait/experiment/transfer.hpp>
#include <taugait/gait/score.hpp>
#include <taugait/hardware/emulator.hpp>
#include <taugait/hardware/hardware_config.hpp>
#include <taugait/robot/robot.hpp>

namespace taugait::cli {

namespace fs = std::filesystem;
namespace ex = experiment;

namespace {

struct TransferOptions {
  std::string dir, hardware_config, out;
  double latency_ms = 1;
  std::vector<std::string> runs;  // empty = every run with a champion
};

std::string read_all(const fs::path& p) {
  std::ifstream in(p);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// The result file `taugait run --result` wrote.
gait::Score run_result(const fs::path& file, const fs::path& log) {
  if (!fs::exists(file))
    throw std::runtime_error("the replay logged in '" + log.string() + "' wrote no result file '" + file.string() +
                             "':\n" + read_all(log));
  return gait::read_result_file(file);
}

// Whether `file` appeared within `timeout` while `child` runs: a readiness file, not a log line.
bool wait_for_file(const fs::path& file, Child& child, std::chrono::seconds timeout) {
  const auto end = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < end && child.running()) {
    if (fs::exists(file)) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return fs::exists(file);
}

struct Row {
  std::string run;
  double sim_f, sim_fd, sim_fm, servo_fm;
  ex::TransferComparison c;
};

int transfer(const dds::DdsOptions& dds, const TransferOptions& o) {
  const fs::path dir(o.dir);
  const ex::StudyPlan plan = ex::read_study_file(dir);
  const std::string config_dir = !plan.config_dir.empty() && fs::is_directory(plan.config_dir) ? plan.config_dir : "";
  const std::string hw_config =
      o.hardware_config.empty() ? hardware::default_hardware_config_path() : o.hardware_config;
  const hardware::HardwareConfig hw = hardware::load_hardware_config(hw_config);
  const fs::path out = o.out.empty() ? dir / "transfer" : fs::path(o.out);
  fs::create_directories(out);
  std::vector<Row> rows;
  for (const ex::StudyRun& run : ex::study_runs(plan, dir)) {
    const fs::path genome = run.dir / "champion.genome.yaml";
    if (!o.runs.empty() && std::find(o.runs.begin(), o.runs.end(), run.id()) == o.runs.end()) continue;
    if (!fs::exists(genome)) continue;
    if (auto* s = dds::Shutdown::instance(); s && s->requested()) return kExitInterrupted;
    std::cerr << "transfer: " << run.id() << " in the simulator";
    std::vector<std::string> common = dds_arguments(dds);
    auto replay = [&](std::vector<std::string> extra, const fs::path& csv, const fs::path& log) {
      const fs::path result = fs::path(log).replace_extension(".result.json");
      std::vector<std::string> args = common;
      args.insert(args.end(), {"run", genome.string(), "--csv", csv.string(), "--result", result.string()});
      if (!config_dir.empty()) args.insert(args.end(), {"--config-dir", config_dir});
      args.insert(args.end(), extra.begin(), extra.end());
      fs::remove(log);
      fs::remove(result);
      Child c(args, log.string());
      if (c.wait() != 0) throw std::runtime_error("the replay of " + genome.string() + " failed:\n" + read_all(log));
      return run_result(result, log);
    };
    const gait::Score sim = replay({"--lockstep"}, out / (run.id() + ".sim.csv"), out / (run.id() + ".sim.log"));
    std::cerr << ", through the bridge";
    gait::Score servo;
    {
      std::vector<std::uint8_t> ids;
      for (const auto& j : hw.joints) ids.push_back(j.id);
      hardware::Emulator emulator(ids, std::chrono::microseconds(static_cast<long>(o.latency_ms * 1000)));
      const fs::path bridge_log = out / (run.id() + ".bridge.log"), ready = out / (run.id() + ".bridge.ready");
      fs::remove(bridge_log);
      fs::remove(ready);
      std::vector<std::string> args = common;
      args.insert(args.end(),
                  {"bridge", "--port", emulator.port(), "--config", hw_config, "--ready-file", ready.string()});
      Child bridge(args, bridge_log.string());
      if (!wait_for_file(ready, bridge, std::chrono::seconds(30)))
        throw std::runtime_error("the bridge did not come up:\n" + read_all(bridge_log));
      // The bridge's start-up ramp caps the first moves; the trial starts after it.
      std::this_thread::sleep_for(std::chrono::duration<double>(hw.ramp_time + 0.2));
      servo = replay({"--no-sim"}, out / (run.id() + ".bridge.csv"), out / (run.id() + ".servo.log"));
      bridge.terminate();
      (void)bridge.wait(10000);  // one still running is killed by its destructor
    }
    const ex::JointSignals a = ex::read_signals_csv((out / (run.id() + ".sim.csv")).string());
    const ex::JointSignals b = ex::read_signals_csv((out / (run.id() + ".bridge.csv")).string());
    Row r{run.id(),
          sim.fitness,
          sim.fitness_distance,
          sim.fitness_frequency,
          servo.fitness_frequency,
          ex::compare_signals(a, b, 0.0)};
    std::cerr << fmt::format(": F_m {:.2f} / {:.2f}, joints differ by {:.3f} rad RMS\n", r.sim_fm, r.servo_fm,
                             r.c.position_rms);
    rows.push_back(r);
  }
  if (rows.empty()) throw BadInput("'" + dir.string() + "' has no champion.genome.yaml in its runs");

  std::ofstream csv(out / "transfer.csv");
  csv << "run,sim_F,sim_F_d,sim_F_m,servo_F_m,ticks,position_rms,command_rms,sim_tracking_rms,servo_tracking_rms";
  for (const char* n : robot::kJointNames) csv << ",position_rms_" << n;
  csv << "\n";
  for (const Row& r : rows) {
    csv << fmt::format("{},{},{},{},{},{},{},{},{},{}", r.run, r.sim_f, r.sim_fd, r.sim_fm, r.servo_fm, r.c.ticks,
                       r.c.position_rms, r.c.command_rms, r.c.sim_tracking_rms, r.c.servo_tracking_rms);
    for (double v : r.c.position_rms_joint) csv << fmt::format(",{}", v);
    csv << "\n";
  }
  std::ofstream md(out / "transfer.md");
  md << "# Sim-to-real check: " << dir.filename().string() << "\n\n"
     << "Each champion replayed in the simulator (lock-step) and in real time through controller -> `taugait bridge` "
        "-> nine emulated AX-12A (`"
     << fmt::format("{}", o.latency_ms)
     << " ms` emulated USB adapter latency), after the bridge's start-up ramp. The emulated servos have no load, no "
        "ground and no odometry: distance (F_d) is not comparable; F_m (motor frequency, from measured joints), the "
        "joint trajectories and the tracking errors are. All errors are RMS over ticks and joints, in rad.\n\n"
     << "| run | sim F | sim F_d | sim F_m | servo F_m | joints sim vs servo | commands sim vs servo | tracking sim | "
        "tracking servo |\n|---|---|---|---|---|---|---|---|---|\n";
  for (const Row& r : rows)
    md << fmt::format("| {} | {:.3f} | {:.3f} | {:.3f} | {:.3f} | {:.3f} | {:.3f} | {:.3f} | {:.3f} |\n", r.run,
                      r.sim_f, r.sim_fd, r.sim_fm, r.servo_fm, r.c.position_rms, r.c.command_rms, r.c.sim_tracking_rms,
                      r.c.servo_tracking_rms);
  md << "\nCommand: `taugait experiment transfer " << o.dir << " --latency-ms " << o.latency_ms
     << "`. Commands that differ by 0 mean the controller ignores its feedback (an open-loop gait); otherwise they "
        "differ where the measured joints do. The emulated servos move at their speed limit (59 rpm) without load, so "
        "the servo side's tracking error is a lower bound for a real robot, whose load the simulator models.\n";
  std::cout << "transfer results: " << (out / "transfer.md").string() << "\n";
  return 0;
}

}  // namespace

void add_transfer_command(CLI::App* experiment, CommonOptions& common, int& status) {
  auto o = std::make_shared<TransferOptions>();
  auto* t = experiment->add_subcommand(
      "transfer",
      "Sim-to-real check: each champion in the simulator and through controller -> bridge -> emulated servos");
  t->add_option("dir", o->dir, "Study directory")->required()->check(CLI::ExistingDirectory);
  t->add_option("--hardware-config", o->hardware_config, "Bus config [default: configs/hardware/quadratot.yaml]")
      ->check(CLI::ExistingFile);
  t->add_option("--latency-ms", o->latency_ms, "Emulated USB adapter latency")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 64.0));
  t->add_option("--run", o->runs, "Only this run (e.g. tau-hyperneat-3; repeatable)");
  t->add_option("--out", o->out, "Where the signals and transfer.md go [default: DIR/transfer]");
  t->callback([&, o] { status = transfer(common.dds, *o); });
}

}  // namespace taugait::cli
