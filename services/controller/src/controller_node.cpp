#include <taugait/controller/controller_node.hpp>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <spdlog/spdlog.h>

#include <atomic>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <system_error>
#include <thread>

#include <taugait/config/output_file.hpp>
#include <taugait/controller/controller_core.hpp>
#include <taugait/controller/dds_robot.hpp>
#include <taugait/controller/dds_trial.hpp>
#include <taugait/dds/shutdown.hpp>
#include <taugait/errors/errors.hpp>
#include <taugait/evolution/serialization.hpp>
#include <taugait/gait/genome_msg.hpp>
#include <taugait/gait/score.hpp>
#include <taugait/process/child_process.hpp>
#include <taugait/robot/periodic_clock.hpp>
#include <taugait/sim/signals_csv.hpp>
#include <taugait/sim/trial.hpp>

namespace taugait::controller {

namespace ev = evolution;

namespace {

bool stopping() {
  auto* s = dds::Shutdown::instance();
  return s && s->requested();
}

// Once a second: the ticks the 160 Hz clock skipped because this process fell behind.
void warn_of_skipped_ticks(robot::PeriodicClock& clock) {
  if (const auto skipped = clock.take_skipped())
    spdlog::warn("fell behind real time: {} control periods ({:.0f} ms) skipped instead of sent in a burst", skipped,
                 1e3 * static_cast<double>(skipped) * clock.period_seconds());
}

// `taugait sim` for a replay: a second participant, a separate process, in this one's namespace
// and domain, with its clock.
std::vector<std::string> simulator_arguments(const dds::DdsOptions& dds_in, const ReplayOptions& o) {
  std::vector<std::string> args{"taugait"};
  const auto common = dds::command_line_arguments(dds_in);
  args.insert(args.end(), common.begin(), common.end());
  args.insert(args.end(), {"--log-level", "warn", "sim", "--clock", o.lockstep ? "lockstep" : "realtime"});
  if (!o.config_dir.empty()) args.insert(args.end(), {"--config-dir", o.config_dir});
  return args;
}

// The score on stdout: a line for people, then exact values for comparisons (shortest-exact
// doubles).
void print_result(const sim::TrialResult& r) {
  std::cout << fmt::format(
      "fitness {:.4f} (F_d {:.4f}, F_m {:.4f}), distance {:.4f} m, leg frequencies [{:.2f}] Hz{}\n", r.fitness,
      r.fitness_distance, r.fitness_frequency, r.distance, fmt::join(r.leg_frequency, " "), r.fell ? ", fell" : "");
  std::cout << fmt::format(
      "result: {{\"fitness\": {}, \"fitness_distance\": {}, \"fitness_frequency\": {}, \"distance\": {}, \"fell\": "
      "{}}}\n",
      r.fitness, r.fitness_distance, r.fitness_frequency, r.distance, r.fell);
}

ev::Method method_of(const ev::GenomeFile& f) {
  if (f.method.empty()) throw BadInput("the genome file names no method (hyperneat or tau-hyperneat)");
  return ev::method_from_name(f.method);
}

}  // namespace

int run_controller(const dds::DdsOptions& dds_in, const ControllerOptions& o) {
  const dds::DdsOptions dds_options = dds::for_component(dds_in, "taugait controller", "controller");
  dds::Participant participant(dds_options);
  std::atomic<bool> deadline_missed{false};
  dds::ReaderOptions ro;
  ro.on_deadline_missed = [&] { deadline_missed = true; };
  const gait::GaitSetup setup = gait::load_gait_setup(ev::Method::tau_hyperneat, o.config_dir);
  DdsRobot robot(participant, "controller", setup.sim.model.joint_names(), ro,
                 o.lockstep ? Loop::lockstep : Loop::realtime);
  ControllerCore core(setup);
  if (!o.genome_file.empty()) {
    const auto f = ev::load_genome(o.genome_file);
    core.offer(f.genome, method_of(f));
    spdlog::info("genome {} ({}) from {}", f.genome.id, f.method, o.genome_file);
  }
  std::optional<dds::Reader<msg::Champion>> champions;
  std::optional<dds::Reader<msg::Genome>> genomes;
  if (o.follow == Follow::champion) champions.emplace(participant, msg::kChampionTopic);
  if (o.follow == Follow::genome) genomes.emplace(participant, msg::kGenomeTopic);
  auto take_genomes = [&] {
    msg::Champion c;
    while (champions && champions->take(c)) {
      try {
        core.offer(gait::from_msg(c.genome()), ev::method_from_name(c.genome().method().to_string()));
        spdlog::info("champion of run {} (generation {}, fitness {:.3f}) staged", c.run_id().to_string(),
                     c.generation(), c.fitness());
      } catch (const BadInput& e) {
        spdlog::warn("champion refused: {}", e.what());
      }
    }
    msg::Genome g;
    while (genomes && genomes->take(g)) {
      try {
        core.offer(gait::from_msg(g), ev::method_from_name(g.method().to_string()));
        spdlog::info("genome {} staged", g.id());
      } catch (const BadInput& e) {
        spdlog::warn("genome refused: {}", e.what());
      }
    }
  };
  spdlog::info("controller up ({})", o.lockstep ? "lock-step" : "160 Hz real time");
  robot::JointTargets last = robot::zero_targets(robot.joint_count());  // until the first tick
  bool holding = false;
  const double rate = core.setup().sim.trial.control_rate;
  robot::PeriodicClock ticker(rate);
  while (!stopping() && (o.ticks == 0 || core.ticks() < o.ticks)) {
    take_genomes();
    if (o.lockstep) {
      // One tick per fresh state: send, then wait for the answer.
      last = core.tick();
      robot.write(last);
      if (!robot.wait_for(last.seq, std::chrono::seconds(2))) {
        spdlog::warn("no state answered command {} within 2 s; going on with the next tick", last.seq);
      }
      continue;
    }
    const bool fresh = robot.poll();
    if (deadline_missed.exchange(false) && !fresh) {
      if (!holding) spdlog::warn("joint states stopped (deadline missed): holding the last command");
      holding = true;
    }
    if (holding && fresh) {
      spdlog::info("joint states are back (from '{}'): carrying on", robot.owner());
      holding = false;
    }
    if (!holding) last = core.tick();
    robot.write(last);
    ticker.sleep();
    if (core.ticks() % static_cast<std::uint64_t>(rate) == 0) warn_of_skipped_ticks(ticker);
  }
  spdlog::info("controller down after {} ticks ({} periods skipped)", core.ticks(), ticker.skipped());
  return 0;
}

int run_replay(const dds::DdsOptions& dds_in, const ReplayOptions& o) {
  const ev::GenomeFile file = ev::load_genome(o.genome_file);
  // The signals file is opened before the trial, so a path that cannot be written fails at once.
  std::ofstream csv;
  if (!o.csv.empty()) {
    if (std::filesystem::is_directory(o.csv)) throw std::runtime_error("--csv '" + o.csv + "' is a directory");
    csv.open(o.csv);
    if (!csv)
      throw std::runtime_error("cannot write the joint signals to '" + o.csv +
                               "': " + std::generic_category().message(errno));
  }
  // And the result file's directory is checked before the trial, for the same reason.
  if (!o.result_file.empty()) {
    const auto dir = std::filesystem::absolute(o.result_file).parent_path();
    if (!std::filesystem::is_directory(dir))
      throw std::runtime_error("--result '" + o.result_file + "': no directory '" + dir.string() + "' to write it in");
    if (std::filesystem::is_directory(o.result_file))
      throw std::runtime_error("--result '" + o.result_file + "' is a directory");
  }
  gait::GaitSetup setup = gait::load_gait_setup(method_of(file), o.config_dir);
  ControllerCore core(setup);
  core.offer(file.genome, setup.method);
  std::optional<process::ChildProcess> simulator;  // stopped when this function returns, however it returns
  if (o.start_simulator) simulator.emplace(simulator_arguments(dds_in, o));

  const dds::DdsOptions dds_options = dds::for_component(dds_in, "taugait run", "controller");
  dds::Participant participant(dds_options);
  DdsRobot robot(participant, "run", setup.sim.model.joint_names(), {}, o.lockstep ? Loop::lockstep : Loop::realtime);
  // A simulator we started publishes odometry; a robot we did not start may have none (the bridge).
  if (!robot.connect(std::chrono::seconds(20), o.start_simulator ? std::chrono::seconds(20) : std::chrono::seconds(2)))
    throw std::runtime_error("no robot answered on rt/taugait/joint_state within 20 s");
  if (!robot.has_odometry()) {
    if (o.lockstep) throw std::runtime_error("a lock-step trial needs a simulator (no rt/taugait/odometry heard)");
    spdlog::warn(
        "no rt/taugait/odometry: the robot's distance is not measured, so F_d (and F) mean nothing here; F_m stands");
  }
  sim::TrialParams params = setup.sim.trial;
  params.record_signals = !o.csv.empty();
  spdlog::info("replaying genome {} ({}) for {} s, {}", file.genome.id, file.method, params.duration,
               o.lockstep ? "lock-step" : "real time");
  const auto trial_start = std::chrono::steady_clock::now();
  const sim::TrialResult r =
      o.lockstep ? run_lockstep_trial(robot, core, params) : run_realtime_trial(robot, core, params, &stopping);
  if (r.fell)
    spdlog::info("the torso touched the ground {:.2f} s into the trial{}", r.fall_time,
                 params.fall_policy == sim::FallPolicy::ignore ? "" : ": the trial ended there");
  spdlog::info("trial wall time {:.1f} ms",
               std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - trial_start).count());
  if (stopping()) {
    // Part of a trial is not a score: nothing is printed or written as if it were.
    std::cerr << "interrupted: the trial did not finish, so there is no fitness\n";
    return kExitInterrupted;
  }
  print_result(r);
  if (!o.result_file.empty())
    config::write_file_atomically_or_throw<std::runtime_error>(o.result_file,
                                                               gait::result_json(gait::score_of(r), r.fall_time));
  if (r.signals && csv.is_open()) {
    sim::write_signals_csv(csv, *r.signals, setup.sim.model.joint_names());
    csv.close();
    if (csv.fail()) throw std::runtime_error("writing the joint signals to '" + o.csv + "' failed");
    spdlog::info("joint signals written to {}", o.csv);
  }
  return 0;
}

}  // namespace taugait::controller
