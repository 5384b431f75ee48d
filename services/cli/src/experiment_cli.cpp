#include <taugait/cli/experiment_cli.hpp>

#include <fmt/format.h>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>
#include <thread>

#include <taugait/build_info/build_info.hpp>
#include <taugait/cli/child.hpp>
#include <taugait/config/config_set.hpp>
#include <taugait/dds/endpoint.hpp>
#include <taugait/dds/participant.hpp>
#include <taugait/dds/shutdown.hpp>
#include <taugait/dds/take_loop.hpp>
#include <taugait/errors/errors.hpp>
#include <taugait/evolution/serialization.hpp>
#include <taugait/evolution_service/plot_script.hpp>
#include <taugait/evolution_service/run_directory.hpp>
#include <taugait/experiment/delay_ablation.hpp>
#include <taugait/experiment/experiment_definition.hpp>
#include <taugait/experiment/network_drawings.hpp>
#include <taugait/experiment/robustness.hpp>
#include <taugait/experiment/study.hpp>
#include <taugait/experiment/study_analysis.hpp>
#include <taugait/experiment/study_comparison.hpp>
#include <taugait/experiment/study_progress.hpp>
#include <taugait/experiment/study_report.hpp>
#include <taugait/experiment/study_resume.hpp>
#include <taugait/experiment/study_runner.hpp>
#include <taugait/gait/setup_fingerprint.hpp>
#include <taugait/sim/robot_model.hpp>
#include <taugait/sim/sim_config.hpp>
#include <taugait/view/render.hpp>
#include <taugait/view/view_node.hpp>

namespace taugait::cli {

namespace fs = std::filesystem;
namespace ex = experiment;
namespace es = evolution_service;
using Clock = std::chrono::steady_clock;

namespace {

struct StudyOptions {
  std::string experiment = "paper";  // a name in configs/experiments/ or a file
  // Given on the command line, these replace the experiment file's (--generations also extends a
  // resumed study).
  std::optional<std::uint32_t> runs, generations, population;
  std::optional<std::uint64_t> seed;
  std::string neat_config, config_dir;
  std::string out, resume;
  unsigned workers = std::max(1u, std::thread::hardware_concurrency());
  unsigned parallel_runs = 2;
  bool allow_other_binary = false;  // resume a study begun by another binary
  bool blind = false;               // the progress line without any run's F
};

std::string study_command(const fs::path& dir, const ex::StudyPlan& p) {
  // The directory as seen from where the command was run (no machine's absolute path in reports).
  std::error_code ec;
  const fs::path out = fs::proximate(fs::absolute(dir), fs::current_path(), ec);
  return fmt::format(
      "scripts/isolated build/bin/taugait experiment run {} --runs {} --generations {} --population {} "
      "--seed {} --out {}",
      p.name, p.runs, p.generations, p.population, p.seed, (ec ? dir : out).generic_string());
}

// Each method's best champion walking, from the signals analyse_study() wrote; false on failure
// (logged: the rest of the analysis stands).
bool animate_best_champions(const fs::path& dir, const ex::StudyAnalysis& a) {
  fs::create_directories(dir / "figures" / "animations");
  view::RenderOptions o;
  o.width = 480, o.height = 270, o.fps = 15;
  std::vector<std::string> joint_names;
  try {
    const std::string urdf = config::ConfigSet(a.plan.config_dir).robot_urdf().string();
    o.urdf_text = view::read_urdf(urdf);
    joint_names = sim::servo_joint_order(o.urdf_text, urdf);
  } catch (const std::exception& e) {  // an unreadable URDF, or one urdfdom cannot parse
    spdlog::error("cannot animate the champions: {}", e.what());
    return false;
  }
  bool ok = true;
  for (const std::string& method : a.plan.methods) {
    const ex::BestChampion best = ex::best_champion(a, method);
    if (!best.shown) continue;
    o.out = dir / ex::champion_animation(method);
    try {
      view::ReplayTimeline t =
          view::load_replay(dir / "analysis" / "signals" / (best.shown->run.id() + ".csv"), joint_names);
      t.file = best.shown->run.id();  // the page's title, not a machine's path
      view::render_animation(t, o);
      std::cerr << "animated " << method << "'s best champion: " << o.out.string() << "\n";
    } catch (const std::exception& e) {
      spdlog::error("cannot animate {}'s best champion: {}", method, e.what());
      ok = false;
    }
  }
  return ok;
}

int analyze(const fs::path& dir, bool animations = false) {
  std::cerr << "analysing the finished runs of " << dir.string() << " (replaying each champion)\n";
  const ex::StudyAnalysis a = ex::analyse_study(dir);
  fs::create_directories(dir / "figures");
  bool plotted = evolution_service::run_plot_script("plot_study.py", dir, dir / "figures" / "plot.log");
  ex::draw_champion_networks(dir, a);
  if (animations) plotted &= animate_best_champions(dir, a);
  const fs::path report = ex::write_study_report(dir, a, ex::read_timing_file(dir));
  std::cout << fmt::format("{} finished runs analysed; report: {}\n", a.runs.size(), report.string());
  return plotted ? 0 : 1;
}

// The run files StudyRunner reads: each run's checkpoint and the run id its service wrote.
class DirectoryRunFiles final : public ex::RunFiles {
 public:
  bool has_checkpoint(const fs::path& run_dir) const override { return evolution::has_run_checkpoint(run_dir); }
  std::uint32_t finished_generations(const fs::path& run_dir) const override {
    return ex::finished_generations(run_dir);
  }
  std::string wire_run_id(const fs::path& run_dir) const override { return es::run_id_in(run_dir); }
};

// timing.yaml as this session begins: the sessions before it, and how this one runs.
ex::StudyTiming session_timing(const fs::path& dir, const ex::StudyPlan& plan, const StudyOptions& o) {
  ex::StudyTiming timing = ex::read_timing_file(dir);
  timing.workers = o.workers;
  timing.parallel_runs = o.parallel_runs;
  timing.cores = std::thread::hardware_concurrency();
  timing.command = study_command(dir, plan);
  return timing;
}

// Evolves every unfinished run of the study: `parallel_runs` evolution services at once, all on
// the same worker processes; StudyRunner decides which run when. This shell adds the processes,
// the DDS progress reader, the clock, the progress line and timing.yaml. Returns 0 when every run
// is finished.
int evolve_runs(const dds::DdsOptions& dds_options, const fs::path& dir, const ex::StudyPlan& plan,
                const StudyOptions& o) {
  const std::string log = (dir / "processes.log").string();
  ChildLauncher launcher(log);
  process::RunSupervisor supervisor(launcher);  // services by study run id
  const DirectoryRunFiles files;
  ex::StudyRunner runner(plan, dir, {o.parallel_runs, o.allow_other_binary, dds_arguments(dds_options)}, supervisor,
                         files);
  if (runner.done()) return 0;
  ex::StudyTiming timing = session_timing(dir, plan, o);
  const double wall_before = timing.wall_seconds, evaluations_before = timing.evaluations;
  std::cerr << fmt::format(
      "taugait experiment: {} of {} runs to evolve ({} x {} genomes each), {} worker process(es), {} run(s) at once; "
      "logs: {}\n",
      runner.scheduler().runs_to_evolve(), runner.scheduler().runs(), plan.generations, plan.population, o.workers,
      o.parallel_runs, log);
  for (const auto& args : worker_arguments(o.workers, "study", dds_options, plan.config_dir))
    supervisor.start_worker(args);

  const dds::DdsOptions mine = dds::for_component(dds_options, "taugait experiment", "monitor");
  dds::Participant participant(mine);
  dds::Reader<msg::RunProgress> progress(participant, msg::kRunProgressTopic);
  const bool tty = isatty(2);
  const auto started = Clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(Clock::now() - started).count(); };
  auto show = [&] {
    std::cerr << (tty ? "\r\033[K" : "") << ex::study_progress_line(runner.progress_inputs(elapsed(), o.blind))
              << (tty ? "" : "\n") << std::flush;
  };
  auto save_timing = [&] {
    timing.wall_seconds = wall_before + elapsed();
    timing.evaluations =
        evaluations_before + static_cast<double>(runner.scheduler().generations_this_session()) * plan.population;
    ex::write_timing_file(dir, timing);
  };

  dds::TakeLoop loop;
  loop.add(progress, [&] {
    msg::RunProgress p;
    bool changed = false;
    while (progress.take(p)) changed |= runner.progress(p.run_id().to_string(), p.generation(), p.best_fitness_ever());
    if (changed) show();
  });
  auto* shutdown = dds::Shutdown::instance();
  loop.run(std::chrono::milliseconds(200), [&] {
    if (shutdown && shutdown->requested()) {
      loop.stop();
      return;
    }
    const ex::StudyRunner::Step step = runner.step();
    for (const std::string& problem : step.problems) spdlog::error("{}; see {}", problem, log);
    if (step.changed) {
      save_timing();
      show();
    }
    if (runner.failed() || runner.done()) loop.stop();
  });
  if (tty) std::cerr << "\n";
  const bool interrupted = shutdown && shutdown->requested();
  (void)supervisor.stop();  // the services first (each writes its last generation), then the workers
  save_timing();
  if (interrupted || runner.failed()) {
    std::cerr << fmt::format(
        "{}: every run keeps its last finished generation in {}; continue with\n"
        "  taugait experiment run --resume {}\n",
        interrupted ? "interrupted" : "a run failed", dir.string(), dir.string());
    return interrupted ? kExitInterrupted : runner.failed();
  }
  return 0;
}

// The git commit of the source tree this binary was built from ("-dirty" with local changes),
// recorded at build time, or "unknown" without git.
std::string source_commit() {
  return std::string(build_info::commit());
}

// A new study of the experiment `o.experiment`: its plan, and its own configs under <dir>/configs.
std::pair<fs::path, ex::StudyPlan> begin_study(const StudyOptions& o) {
  const std::string base = config::ConfigSet(o.config_dir).root().string();
  const fs::path file = ex::find_experiment(o.experiment, base);
  const ex::ExperimentDefinition def = ex::load_experiment(file);
  ex::StudyPlan plan;
  plan.name = def.name;
  plan.description = def.description;
  plan.methods = def.methods;
  plan.runs = o.runs.value_or(def.runs);
  plan.generations = o.generations.value_or(def.generations);
  plan.population = o.population.value_or(def.population);
  plan.seed = o.seed.value_or(def.seed);
  plan.primary_endpoint = ex::endpoint_name(def.primary_endpoint);
  const fs::path dir = o.out.empty() ? fs::path(fmt::format("studies/{}-s{}", plan.name, plan.seed)) : fs::path(o.out);
  if (fs::exists(dir / "study.yaml")) {
    throw BadInput("'" + dir.string() + "' already holds a study; continue it with --resume " + dir.string() +
                   " or choose another --out");
  }
  // A study writes only into a directory it creates (or an empty one): never over somebody's
  // files, and so never over base configs inside it.
  if (fs::exists(dir) && !fs::is_empty(dir)) {
    throw BadInput("'" + dir.string() + "' is not empty (it holds '" +
                   fs::directory_iterator(dir)->path().filename().string() +
                   "'): a study is written into a new directory; choose another --out");
  }
  fs::create_directories(dir);
  const fs::path neat = ex::write_study_configs(def, file, base, dir / "configs", o.neat_config);
  fs::copy_file(file, dir / "configs" / "experiment.yaml", fs::copy_options::overwrite_existing);
  plan.config_dir = fs::absolute(dir / "configs").lexically_normal().string();
  plan.neat_config = fs::absolute(neat).lexically_normal().string();
  plan.source_commit = source_commit();
  plan.setup_fingerprint = gait::setup_fingerprint(plan.config_dir);
  plan.neat_config_hash = ex::neat_config_hash(plan.neat_config);
  ex::write_study_file(dir, plan);
  std::cerr << fmt::format("study '{}' of {} ({}), its configs in {}\n", plan.name, file.string(),
                           def.description.empty() ? "no description" : def.description, (dir / "configs").string());
  return {dir, plan};
}

int run_study(const dds::DdsOptions& dds_options, StudyOptions o) {
  fs::path dir;
  ex::StudyPlan plan;
  if (!o.resume.empty()) {
    dir = o.resume;
    plan = ex::read_study_file(dir);
    for (const std::string& w : ex::check_resumable(dir, plan, source_commit(), o.allow_other_binary))
      spdlog::warn("{}", w);
    if (o.generations && *o.generations != plan.generations) {
      plan.generations = *o.generations;  // extend (or shorten) the budget of every run
      ex::write_study_file(dir, plan);
    }
  } else {
    std::tie(dir, plan) = begin_study(o);
  }
  // One process per study: a second one would start the same runs and find them locked.
  const es::RunDirectoryLock lock(dir, "study.lock", "this study is already running");
  const int status = evolve_runs(dds_options, dir, plan, o);
  if (status != 0) return status;
  return analyze(dir);
}

// The options `experiment run` and `experiment paper` share.
void add_study_options(CLI::App* p, const std::shared_ptr<StudyOptions>& o) {
  CLI::Option* resume =
      p->add_option("--resume", o->resume, "Continue the study in this directory (finished runs are kept)")
          ->check(CLI::ExistingDirectory);
  p->add_option("--runs", o->runs, "Runs per method [default: the experiment's]")
      ->check(CLI::Range(1, 1000))
      ->excludes(resume);
  p->add_option("--generations", o->generations,
                "Generations per run [default: the experiment's; with --resume it extends the study]")
      ->check(CLI::Range(1, 100000));
  p->add_option("--population", o->population, "Genomes per generation [default: the experiment's]")
      ->check(CLI::Range(2, 100000))
      ->excludes(resume);
  p->add_option("--seed", o->seed, "Seed of run 1 (run k uses seed + k - 1, the same for every method)")
      ->check(CLI::NonNegativeNumber)
      ->excludes(resume);
  p->add_option("--workers", o->workers,
                "Evaluation worker processes on this host (0: only workers started elsewhere, e.g. on other hosts)")
      ->capture_default_str()
      ->check(CLI::Range(0, 256));
  p->add_option("--parallel-runs", o->parallel_runs,
                "Evolution services at once (2 keeps the workers busy through each generation's tail)")
      ->capture_default_str()
      ->check(CLI::Range(1, 64));
  p->add_option("--neat", o->neat_config, "Base NEAT parameters [default: the experiment's, in configs/neat/]")
      ->check(CLI::ExistingFile)
      ->excludes(resume);
  p->add_option("--config-dir", o->config_dir,
                "Base robot, sim and substrate configs, and experiments/ [default: the built-in configs/]")
      ->check(CLI::ExistingDirectory)
      ->excludes(resume);
  p->add_option("--out", o->out, "Study directory [default: studies/<experiment>-s<seed>]")->excludes(resume);
  p->add_flag("--blind", o->blind,
              "Show each run's generation but not its F while the study runs (for a pre-registered study, whose "
              "endpoint nobody should watch before the analysis)");
  p->add_flag("--allow-other-binary", o->allow_other_binary,
              "With --resume: go on although the study was begun by another binary (each run's run.yaml records "
              "its sessions' binaries)")
      ->needs(resume);
}

// `run NAME|FILE` runs any experiment; `paper` is `run paper`, the seed paper's own study.
void add_run_commands(CLI::App* e, CommonOptions& common, int& status) {
  auto run_options = std::make_shared<StudyOptions>();
  run_options->experiment.clear();
  auto* run = e->add_subcommand(
      "run",
      "Run a study from configs/experiments/NAME.yaml (or a file): its methods x runs on shared workers, then the "
      "analysis, figures and report.md; the study keeps its own copy of every config it changed or used");
  run->add_option("experiment", run_options->experiment,
                  "paper, free-rhythm, uncapped, tau-zero, speciation-control, ... or an experiment file");
  add_study_options(run, run_options);
  run->callback([&, run_options] {
    if (run_options->experiment.empty() == run_options->resume.empty())
      throw CLI::ValidationError("experiment run", "give an experiment to begin, or --resume DIR, not both");
    status = run_study(common.dds, *run_options);
  });
  auto paper_options = std::make_shared<StudyOptions>();
  auto* paper = e->add_subcommand(
      "paper",
      "HyperNEAT vs tau-HyperNEAT as in the paper (Table 1): `experiment run paper`, runs x 2 methods on shared "
      "workers, then the analysis, figures (Fig. 5-8) and report.md");
  add_study_options(paper, paper_options);
  paper->callback([&, paper_options] { status = run_study(common.dds, *paper_options); });
}

void add_analyze_command(CLI::App* e, int& status) {
  auto dir = std::make_shared<std::string>();
  auto animations = std::make_shared<bool>(false);
  auto* a = e->add_subcommand("analyze", "Recompute a study's analysis, figures and report.md from its runs");
  a->add_option("dir", *dir, "Study directory")->required()->check(CLI::ExistingDirectory);
  a->add_flag("--animations", *animations,
              "Also animate each method's best champion walking (headless Chromium and ffmpeg, about 30 s each)");
  a->callback([&, dir, animations] { status = analyze(*dir, *animations); });
}

void add_robustness_command(CLI::App* e, int& status) {
  auto robust = std::make_shared<ex::RobustnessOptions>();
  auto robust_dir = std::make_shared<std::string>();
  auto* r = e->add_subcommand("robustness",
                              "Replay every run's champion and its final population's best genomes under seeded "
                              "perturbations (friction, masses, servo torque, command latency, 960 Hz physics) and "
                              "report how much of F each method keeps (robustness/report.md)");
  r->add_option("dir", *robust_dir, "Study directory")->required()->check(CLI::ExistingDirectory);
  r->add_option("--perturbations", robust->perturbations, "Perturbations per genome")
      ->capture_default_str()
      ->check(CLI::Range(1, 100000));
  r->add_option("--top", robust->top, "Best genomes of each final population, besides the champion")
      ->capture_default_str()
      ->check(CLI::Range(0, 100000));
  r->add_option("--seed", robust->seed, "Seed of the perturbations")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  r->add_option("--threads", robust->threads, "Trial threads (0: one per core)")
      ->capture_default_str()
      ->check(CLI::Range(0, 1024));
  r->callback([&, robust, robust_dir] {
    ex::StudyRobustness result = ex::assess_robustness(*robust_dir, *robust);
    result.source_commit = source_commit();
    std::cout << "robustness of " << result.genomes.size()
              << " genomes: " << ex::write_robustness_report(*robust_dir, result).string() << "\n";
    status = 0;
  });
}

void add_ablate_command(CLI::App* e, int& status) {
  auto ablation = std::make_shared<ex::AblationOptions>();
  auto ablation_dir = std::make_shared<std::string>();
  auto* ab = e->add_subcommand("ablate",
                               "Score every tau-hyperneat champion with its delays as evolved, zeroed, shuffled over "
                               "the links and redrawn at random, at the study's physics and a finer one "
                               "(ablation/report.md)");
  ab->add_option("dir", *ablation_dir, "Study directory")->required()->check(CLI::ExistingDirectory);
  ab->add_option("--shuffles", ablation->shuffles, "Shuffles of each champion's delays")
      ->capture_default_str()
      ->check(CLI::Range(0, 100000));
  ab->add_option("--redraws", ablation->redraws, "Random redraws of each champion's delays")
      ->capture_default_str()
      ->check(CLI::Range(0, 100000));
  ab->add_option("--seed", ablation->seed, "Seed of the shuffles and redraws")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  ab->add_option("--fine-substeps", ablation->fine_substeps,
                 "Physics steps per tick of the finer physics (0: only the study's)")
      ->capture_default_str()
      ->check(CLI::Range(0, 64));
  ab->add_option("--threads", ablation->threads, "Trial threads (0: one per core)")
      ->capture_default_str()
      ->check(CLI::Range(0, 1024));
  ab->callback([&, ablation, ablation_dir] {
    ex::StudyAblation result = ex::ablate_study(*ablation_dir, *ablation);
    result.source_commit = source_commit();
    std::cout << "delay ablation of " << result.genomes.size()
              << " champion scorings: " << ex::write_ablation_report(*ablation_dir, result).string() << "\n";
    status = 0;
  });
}

void add_compare_command(CLI::App* e, int& status) {
  auto a = std::make_shared<std::string>(), b = std::make_shared<std::string>();
  auto* c =
      e->add_subcommand("compare",
                        "Compare two studies' shared methods on the per-run endpoints both measured (robust_top10 "
                        "and the secondary endpoints), exploratory, Holm over all rows "
                        "(<first>/comparison/<second's name>.md)");
  c->add_option("first", *a, "Study directory (the report goes under it)")->required()->check(CLI::ExistingDirectory);
  c->add_option("second", *b, "Study directory to compare it with")->required()->check(CLI::ExistingDirectory);
  c->callback([&, a, b] {
    const ex::StudyComparison comparison = ex::compare_studies(*a, *b);
    const fs::path report = ex::write_study_comparison(comparison);
    const fs::path runs = report.parent_path() / (comparison.b.name + "_runs.csv");
    const bool drawn =
        evolution_service::run_plot_script("plot_comparison.py", runs, report.parent_path() / "plot.log");
    std::cout << "comparison: " << report.string() << (drawn ? " (figure beside it)" : "") << "\n";
    status = 0;
  });
}

}  // namespace

void add_experiment_commands(CLI::App& app, CommonOptions& common, int& status) {
  auto* e = app.add_subcommand("experiment", "Studies over many runs: the seed paper's experiment and its report");
  e->require_subcommand(1);
  add_run_commands(e, common, status);
  add_analyze_command(e, status);
  add_robustness_command(e, status);
  add_ablate_command(e, status);
  add_compare_command(e, status);
  add_transfer_command(e, common, status);
}

}  // namespace taugait::cli
