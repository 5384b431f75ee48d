#include <taugait/cli/evolution_cli.hpp>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <map>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include <taugait/cli/child.hpp>
#include <taugait/dds/endpoint.hpp>
#include <taugait/dds/participant.hpp>
#include <taugait/dds/shutdown.hpp>
#include <taugait/dds/take_loop.hpp>
#include <taugait/errors/errors.hpp>
#include <taugait/evolution/serialization.hpp>
#include <taugait/evolution/substrate.hpp>
#include <taugait/evolution_service/evolution_service.hpp>
#include <taugait/evolution_service/worker.hpp>
#include <taugait/experiment/progress_format.hpp>
#include <taugait/gait/score.hpp>

namespace taugait::cli {

namespace es = evolution_service;
namespace ev = evolution;

namespace {

void add_run_options(CLI::App* c, es::EvolutionOptions& o) {
  // A resumed run is what its run.yaml and checkpoint say: options that would define another run
  // are refused with --resume rather than silently ignored (--generations extends the budget).
  CLI::Option* resume =
      c->add_option("--resume", o.resume, "Continue the run in this directory")->check(CLI::ExistingDirectory);
  c->add_option("--method", o.method,
                "hyperneat, tau-hyperneat, tau-zero (tau-HyperNEAT's CPPN, delays forced to 0), tau-fixed (its "
                "CPPN, each link's delay fixed by the link's place) or hyperneat-leaky (HyperNEAT on leaky-integrator "
                "nodes: memory without delays)")
      ->check(CLI::IsMember(std::vector<std::string>(std::begin(ev::kMethodNames), std::end(ev::kMethodNames))))
      ->capture_default_str()
      ->excludes(resume);
  c->add_option("--seed", o.seed, "Seed of the run's random engine")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber)
      ->excludes(resume);
  c->add_option("--generations", o.generations, "Generations (overrides the NEAT config)")
      ->check(CLI::Range(1, 1000000));
  c->add_option("--population", o.population, "Genomes per generation (overrides the NEAT config)")
      ->check(CLI::Range(2, 100000))
      ->excludes(resume);
  c->add_option("--neat", o.neat_config, "NEAT parameters (YAML) [default: configs/neat/paper.yaml]")
      ->check(CLI::ExistingFile)
      ->excludes(resume);
  c->add_option("--config-dir", o.config_dir, "Robot, sim and substrate configs [default: the built-in configs/]")
      ->check(CLI::ExistingDirectory);
  c->add_option("--out", o.out, "Run directory [default: runs/<time>-<method>-s<seed>]")->excludes(resume);
  c->add_flag("--allow-other-binary", o.allow_other_binary,
              "With --resume: go on although this binary (commit, build type) is not the one of the run's last "
              "session (run.yaml records it)")
      ->needs(resume);
}

// Refuses a run directory that cannot be used, before anything is written into it
// (processes.log comes first): the exit status, or nothing when it can be used.
std::optional<int> refuse_run_directory(const es::EvolutionOptions& o, const std::string& dir,
                                        const std::string& record) {
  if (!o.resume.empty() && !std::filesystem::exists(std::filesystem::path(dir) / "run.yaml")) {
    std::cerr << fmt::format("taugait evolve: '{}' is not a run directory (no run.yaml): nothing to resume\n", dir);
    return kExitBadInput;
  }
  if (o.resume.empty()) {
    try {
      es::check_new_run_directory(dir);  // the service's own rule, before processes.log is written
    } catch (const BadInput& e) {
      std::cerr << "taugait evolve: " << e.what() << "\n";
      return kExitBadInput;
    }
  }
  try {
    SessionRecording::check_target(record);
  } catch (const std::invalid_argument& e) {
    std::cerr << "taugait evolve: " << e.what() << "\n";
    return kExitBadInput;
  }
  // The service takes the lock itself; this only refuses early, before workers start.
  if (std::string holder; es::run_directory_locked(dir, &holder)) {
    std::cerr << fmt::format("taugait evolve: '{}' is in use by {} (an evolution of this run is already running)\n",
                             dir, holder);
    return kExitBadInput;
  }
  return std::nullopt;
}

// The evolution service's arguments: a new run's, or a resumed one's (which takes everything
// but an extended budget from its run.yaml).
std::vector<std::string> service_arguments(const es::EvolutionOptions& o, const std::string& dir) {
  std::vector<std::string> service{"evolution"};
  if (!o.resume.empty()) {
    service.insert(service.end(), {"--resume", o.resume});
    if (o.allow_other_binary) service.push_back("--allow-other-binary");
  } else {
    service.insert(service.end(), {"--out", dir, "--method", o.method, "--seed", std::to_string(o.seed)});
    if (o.population) service.insert(service.end(), {"--population", std::to_string(*o.population)});
    if (!o.neat_config.empty()) service.insert(service.end(), {"--neat", o.neat_config});
    if (!o.config_dir.empty()) service.insert(service.end(), {"--config-dir", o.config_dir});
  }
  if (o.generations) service.insert(service.end(), {"--generations", std::to_string(*o.generations)});
  return service;
}

// Says why the service failed, in its own words (the last errors it logged), and returns the
// command's exit status.
int report_service_failure(int status, const std::string& log, const std::string& dir) {
  std::ifstream in(log);
  std::vector<std::string> errors;
  for (std::string line; std::getline(in, line);) {
    if (line.find("[error]") != std::string::npos) errors.push_back(line);
  }
  std::cerr << fmt::format("the evolution service failed ({}); see {}\n",
                           status < 0 ? "it was killed or did not stop" : "status " + std::to_string(status), log);
  for (std::size_t i = errors.size() > 3 ? errors.size() - 3 : 0; i < errors.size(); ++i) {
    std::cerr << "  " << errors[i] << "\n";
  }
  if (errors.empty()) {
    std::error_code ec;
    const auto space = std::filesystem::space(dir, ec);
    if (!ec && space.available < (1u << 20))
      std::cerr << fmt::format("  it logged no error, and the disk holding {} is full ({} bytes free)\n", dir,
                               space.available);
    else
      std::cerr << "  it logged no error (killed from outside?)\n";
  }
  if (evolution::has_run_checkpoint(dir))
    std::cerr << fmt::format("the last finished generation is kept; continue with\n  taugait evolve --resume {}\n",
                             dir);
  return status < 0 ? 1 : status;
}

// The champion's score and where the run is; 1 when the run left no champion.
int print_champion(const std::string& dir) {
  try {
    const std::string file = dir + "/champion.genome.yaml";
    const gait::ChampionInfo champion = gait::read_champion_info(evolution::load_genome(file), file);
    const gait::Score& c = champion.score;
    std::cout << fmt::format(
        "champion: fitness {:.3f} (F_d {:.3f}, F_m {:.3f}), distance {:.3f} m, generation {}, leg frequencies "
        "[{:.2f}] Hz\nrun directory: {}\n",
        c.fitness, c.fitness_distance, c.fitness_frequency, c.distance, champion.generation,
        fmt::join(c.leg_frequency, " "), dir);
  } catch (const std::exception& e) {
    std::cerr << "no champion: " << e.what() << "\n";
    return 1;
  }
  return 0;
}

int evolve(const dds::DdsOptions& dds_options, es::EvolutionOptions o, unsigned workers, bool paper,
           const std::string& record) {
  if (paper) {
    o.generations = 100;
    o.population = 100;
  }
  if (o.resume.empty() && o.out.empty()) o.out = es::default_run_directory(o.method, o.seed);
  const std::string dir = o.resume.empty() ? o.out : o.resume;
  if (const auto refused = refuse_run_directory(o, dir, record)) return *refused;
  std::filesystem::create_directories(dir);
  const std::string log = dir + "/processes.log";
  // The service and the workers: separate processes, separate participants, this namespace.
  const std::vector<std::string> service = service_arguments(o, dir);
  const std::vector<std::string> common = dds_arguments(dds_options);
  auto with_common = [&](std::vector<std::string> args) {
    args.insert(args.begin(), common.begin(), common.end());
    return args;
  };
  SessionRecording recording(dds_options, record);  // first, so it sees the run from its start
  ChildLauncher launcher(log);
  process::RunSupervisor supervisor(launcher);
  for (const auto& args : worker_arguments(workers, "worker", dds_options, o.config_dir)) supervisor.start_worker(args);
  supervisor.start_service("evolution", with_common(service));
  std::cerr << fmt::format("taugait evolve: {} with {} worker process(es); run directory {} (logs: {})\n", o.method,
                           workers, dir, log);

  // Progress from rt/taugait/run_progress, like any other monitor would see it.
  const dds::DdsOptions mine = dds::for_component(dds_options, "taugait evolve", "monitor");
  dds::Participant participant(mine);
  dds::Reader<msg::RunProgress> progress(participant, msg::kRunProgressTopic);
  const bool tty = isatty(2);
  std::string run_id = es::run_id_in(dir);
  dds::TakeLoop loop;
  loop.add(progress, [&] {
    msg::RunProgress p;
    while (progress.take(p)) {
      // Only this run's progress: its id is in run.yaml once the service has written it.
      if (p.run_id().to_string() != run_id && (run_id = es::run_id_in(dir)) != p.run_id().to_string()) continue;
      const double frac = p.generations() ? static_cast<double>(p.generation()) / p.generations() : 0;
      std::cerr << (tty ? "\r" : "")
                << fmt::format(
                       "[{}] gen {}/{}  best {:.3f}  mean {:.3f}  ever {:.3f}  {} species  {:.1f} eval/s  ETA {}",
                       experiment::progress_bar(frac, 24), p.generation(), p.generations(), p.best_fitness(),
                       p.mean_fitness(), p.best_fitness_ever(), p.species(), p.evaluations_per_second(),
                       experiment::format_duration(p.eta()))
                << (tty ? "" : "\n") << std::flush;
    }
  });
  std::optional<int> exited;  // the service's status, once it ended by itself
  loop.run(std::chrono::milliseconds(100), [&] {
    for (const process::ServiceExit& e : supervisor.take_exits()) exited = e.status;
    if (exited) loop.stop();
  });
  if (tty) std::cerr << "\n";
  auto* shutdown = dds::Shutdown::instance();
  const bool interrupted = shutdown && shutdown->requested();
  // The service first (it writes its last generation), then the workers.
  const std::map<std::string, int> stopped = supervisor.stop();
  const int status = exited ? *exited : stopped.at("evolution");
  if (interrupted) {
    if (evolution::has_run_checkpoint(dir)) {
      std::cerr << fmt::format(
          "interrupted: the last finished generation is kept in {}/checkpoint.yaml; continue with\n"
          "  taugait evolve --resume {}\n",
          dir, dir);
    } else {
      std::cerr << "interrupted before the first generation finished: nothing to resume\n";
    }
    return kExitInterrupted;
  }
  if (status != 0) return report_service_failure(status, log, dir);
  return print_champion(dir);
}

}  // namespace

void add_evolution_commands(CLI::App& app, CommonOptions& common, int& status) {
  auto wo = std::make_shared<es::WorkerOptions>();
  auto* w = app.add_subcommand("worker", "Evaluation worker: runs the trials the evolution service sends it");
  w->add_option("--id", wo->id, "Worker id [default: <host>-<pid>]");
  w->add_option("--config-dir", wo->config_dir, "Robot, sim and substrate configs")->check(CLI::ExistingDirectory);
  w->add_option("--max-requests", wo->max_requests, "Exit after this many evaluations (0 = never)")
      ->check(CLI::NonNegativeNumber);
  w->add_option_function<std::string>(
       "--loop", [wo](const std::string& v) { wo->loop_dds = v == "dds"; },
       "inprocess (default): controller + BulletRobot here; dds: against a separate `taugait sim --clock lockstep`")
      ->check(CLI::IsMember({"inprocess", "dds"}));
  w->callback([&, wo] { status = es::run_worker(common.dds, *wo); });

  auto eo = std::make_shared<es::EvolutionOptions>();
  auto* e = app.add_subcommand("evolution", "The evolution service: NEAT + (tau-)HyperNEAT, scoring on live workers");
  add_run_options(e, *eo);
  e->add_flag("--local", eo->local, "Evaluate in this process (thread pool) instead of on workers");
  e->add_option("--threads", eo->threads, "Threads for --local (0 = all cores)")->check(CLI::Range(0, 1024));
  e->add_flag("!--no-plot", eo->plot, "Do not draw fitness.png/svg at the end");
  e->callback([&, eo] { status = es::run_evolution(common.dds, *eo); });

  auto vo = std::make_shared<es::EvolutionOptions>();
  auto workers = std::make_shared<unsigned>(std::max(1u, std::thread::hardware_concurrency()));
  auto paper = std::make_shared<bool>(false);
  auto* v =
      app.add_subcommand("evolve", "The main job: evolve a gait with the evolution service and one worker per core");
  add_run_options(v, *vo);
  v->add_option("--workers", *workers, "Worker processes")->capture_default_str()->check(CLI::Range(1, 256));
  v->add_flag("--paper", *paper, "The paper's budget: 100 generations x 100 genomes (Table 1)");
  auto record = std::make_shared<std::string>();
  v->add_option("--record", *record,
                "Record the run's topics (progress, champions, evaluations) to this MCAP file (as `taugait record`)");
  v->callback([&, vo, workers, paper, record] { status = evolve(common.dds, *vo, *workers, *paper, *record); });
}

}  // namespace taugait::cli
