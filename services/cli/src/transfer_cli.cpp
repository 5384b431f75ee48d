// `taugait experiment transfer DIR`: the sim-to-real check (experiment/transfer_study.hpp) with
// its real rig. Each champion is replayed by `taugait run` children: in the simulator (lock-step),
// and in real time through controller -> `taugait bridge` -> nine AX-12A on the emulator's
// pseudo-terminal (optionally behind an emulated USB latency), with the bridge's own start-up and
// ramp done before the trial starts. The results go to DIR/transfer/.
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <stdexcept>
#include <thread>

#include <taugait/cli/child.hpp>
#include <taugait/cli/experiment_cli.hpp>
#include <taugait/dds/shutdown.hpp>
#include <taugait/experiment/study.hpp>
#include <taugait/experiment/transfer_study.hpp>
#include <taugait/gait/score.hpp>
#include <taugait/hardware/emulator.hpp>
#include <taugait/hardware/hardware_config.hpp>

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

// The real rig: `taugait run` children, and a `taugait bridge` on an emulated bus for the servo side.
class ProcessTransferRig : public ex::TransferRig {
 public:
  ProcessTransferRig(const dds::DdsOptions& dds, std::string config_dir, std::string hw_config, fs::path out,
                     double latency_ms)
      : common_(dds_arguments(dds)),
        config_dir_(std::move(config_dir)),
        hw_config_(std::move(hw_config)),
        hw_(hardware::load_hardware_config(hw_config_)),
        out_(std::move(out)),
        latency_ms_(latency_ms) {}

  ex::TransferReplay in_simulator(const ex::StudyRun& run) override {
    return replay(run, {"--lockstep"}, out_ / (run.id() + ".sim.csv"), out_ / (run.id() + ".sim.log"));
  }

  ex::TransferReplay through_bridge(const ex::StudyRun& run) override {
    std::vector<std::uint8_t> ids;
    for (const auto& j : hw_.joints) ids.push_back(j.id);
    hardware::Emulator emulator(ids, std::chrono::microseconds(static_cast<long>(latency_ms_ * 1000)));
    const fs::path bridge_log = out_ / (run.id() + ".bridge.log"), ready = out_ / (run.id() + ".bridge.ready");
    fs::remove(bridge_log);
    fs::remove(ready);
    std::vector<std::string> args = common_;
    args.insert(args.end(),
                {"bridge", "--port", emulator.port(), "--config", hw_config_, "--ready-file", ready.string()});
    Child bridge(args, bridge_log.string());
    if (!wait_for_file(ready, bridge, std::chrono::seconds(30)))
      throw std::runtime_error("the bridge did not come up:\n" + read_all(bridge_log));
    // The bridge's start-up ramp caps the first moves; the trial starts after it.
    std::this_thread::sleep_for(std::chrono::duration<double>(hw_.ramp_time + 0.2));
    ex::TransferReplay servo =
        replay(run, {"--no-sim"}, out_ / (run.id() + ".bridge.csv"), out_ / (run.id() + ".servo.log"));
    bridge.terminate();
    (void)bridge.wait(10000);  // one still running is killed by its destructor
    return servo;
  }

 private:
  ex::TransferReplay replay(const ex::StudyRun& run, const std::vector<std::string>& extra, const fs::path& csv,
                            const fs::path& log) const {
    const fs::path genome = run.dir / "champion.genome.yaml";
    const fs::path result = fs::path(log).replace_extension(".result.json");
    std::vector<std::string> args = common_;
    args.insert(args.end(), {"run", genome.string(), "--csv", csv.string(), "--result", result.string()});
    if (!config_dir_.empty()) args.insert(args.end(), {"--config-dir", config_dir_});
    args.insert(args.end(), extra.begin(), extra.end());
    fs::remove(log);
    fs::remove(result);
    Child c(args, log.string());
    if (c.wait() != 0) throw std::runtime_error("the replay of " + genome.string() + " failed:\n" + read_all(log));
    return {run_result(result, log), ex::read_signals_csv(csv.string(), hw_.joint_names())};
  }

  std::vector<std::string> common_;
  std::string config_dir_, hw_config_;
  hardware::HardwareConfig hw_;
  fs::path out_;
  double latency_ms_;
};

int transfer(const dds::DdsOptions& dds, const TransferOptions& o) {
  const fs::path dir(o.dir);
  const ex::StudyPlan plan = ex::read_study_file(dir);
  const std::string config_dir = !plan.config_dir.empty() && fs::is_directory(plan.config_dir) ? plan.config_dir : "";
  const fs::path out = o.out.empty() ? dir / "transfer" : fs::path(o.out);
  fs::create_directories(out);
  ProcessTransferRig rig(dds, config_dir,
                         o.hardware_config.empty() ? hardware::default_hardware_config_path() : o.hardware_config, out,
                         o.latency_ms);
  const ex::TransferSettings settings{o.runs, o.latency_ms, o.dir};
  const auto stop = [] {
    auto* s = dds::Shutdown::instance();
    return s && s->requested();
  };
  const ex::TransferOutcome done = ex::run_transfer(plan, dir, rig, settings, stop, std::cerr);
  if (done.interrupted) return kExitInterrupted;
  ex::write_transfer_files(out, dir.filename().string(), done.rows, settings);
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
