#include <taugait/evolution_service/evolution_service.hpp>

#include <fmt/format.h>
#include <spdlog/spdlog.h>
#include <yaml-cpp/yaml.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>

#include <taugait/dds/endpoint.hpp>
#include <taugait/dds/participant.hpp>
#include <taugait/dds/shutdown.hpp>
#include <taugait/evolution/errors.hpp>
#include <taugait/evolution/population.hpp>
#include <taugait/evolution/serialization.hpp>
#include <taugait/evolution/verified_evaluator.hpp>
#include <taugait/evolution_service/dds_evaluator.hpp>
#include <taugait/evolution_service/plot_script.hpp>
#include <taugait/evolution_service/run_directory.hpp>
#include <taugait/gait/gait.hpp>
#include <taugait/gait/genome_msg.hpp>
#include <taugait/gait/setup_fingerprint.hpp>
#include <taugait/robot_dds/conversions.hpp>
#include <taugait/sim/sim_config.hpp>

namespace taugait::evolution_service {

namespace fs = std::filesystem;
namespace ev = evolution;

namespace {

struct Moments {
  double best = 0, mean = 0, stddev = 0;
};
Moments moments(const std::vector<double>& v) {
  Moments m;
  if (v.empty()) return m;
  m.best = *std::max_element(v.begin(), v.end());
  for (double x : v) m.mean += x;
  m.mean /= static_cast<double>(v.size());
  for (double x : v) m.stddev += (x - m.mean) * (x - m.mean);
  m.stddev = std::sqrt(m.stddev / static_cast<double>(v.size()));
  return m;
}

const char* kCsvHeader =
    "generation,best_fitness,mean_fitness,std_fitness,best_fd,mean_fd,std_fd,best_fm,mean_fm,std_fm,"
    "best_distance,mean_distance,falls,errors,species,threshold,mean_connections,mean_hidden,evaluations,"
    "seconds,evaluations_per_second\n";

// Drops the rows of generations at or after `generation` (written after the checkpoint resumed from).
void keep_generations_before(const fs::path& csv, std::uint32_t generation) {
  std::ifstream in(csv);
  if (!in) return;
  std::string kept, line;
  std::size_t dropped = 0;
  for (bool header = true; std::getline(in, line); header = false) {
    if (!header && !line.empty() && std::strtoul(line.c_str(), nullptr, 10) >= generation) {
      ++dropped;
      continue;
    }
    kept += line + "\n";
  }
  in.close();
  if (dropped) {
    spdlog::info("{}: {} row(s) after the checkpoint dropped; they are computed again", csv.string(), dropped);
    ev::write_file_atomically(csv, kept);
  }
}

}  // namespace

int run_evolution(const dds::DdsOptions& dds_in, const EvolutionOptions& o) {
  RunFile run;
  fs::path dir;
  std::optional<ev::Population> population;
  std::optional<RunDirectoryLock> lock;
  if (!o.resume.empty()) {
    dir = o.resume;
    run = read_run_file(dir);
    lock.emplace(dir);  // before anything in it is read for writing or rewritten
    const ev::LoadedCheckpoint loaded = ev::load_run_checkpoint(dir);
    if (!loaded.refused.empty()) {
      spdlog::error("{}; resuming from the previous checkpoint '{}' (generation {}) instead", loaded.refused,
                    loaded.file.string(), loaded.checkpoint.state.generation);
    }
    const ev::Checkpoint& cp = loaded.checkpoint;
    population.emplace(cp.config, cp.state);
    keep_generations_before(dir / "generations.csv", cp.state.generation);
    if (o.generations && *o.generations != run.generations) {  // extend (or shorten) the budget
      run.generations = *o.generations;
      write_run_file(dir, run);
    }
    spdlog::info("resuming run {} at generation {} of {}", run.run_id, population->generation(), run.generations);
  } else {
    run.method = o.method;
    run.seed = o.seed;
    run.local = o.local;
    // Absolute, so that a resume from another working directory reads the same files.
    run.config_dir = fs::absolute(o.config_dir.empty() ? sim::config_dir() : o.config_dir).lexically_normal().string();
    run.neat_config = o.neat_config.empty() ? run.config_dir + "/neat/paper.yaml"
                                            : fs::absolute(o.neat_config).lexically_normal().string();
    ev::NeatConfig config = ev::load_neat_config(run.neat_config);
    if (o.population) config.population_size = *o.population;
    if (o.generations) config.generations = *o.generations;
    run.generations = config.generations;
    run.population = config.population_size;
    dir = o.out.empty() ? default_run_directory(o.method, o.seed) : o.out;
    check_new_run_directory(dir);
    fs::create_directories(dir);
    lock.emplace(dir);
    check_new_run_directory(dir);  // again under the lock: another service may have started it
    run.run_id = new_run_id(dir);
    const ev::Method method = ev::method_from_name(run.method);
    const auto layout = ev::load_substrate_layout(run.config_dir + "/substrate/quadratot.yaml");
    population.emplace(config, ev::cppn_inputs(layout), ev::cppn_outputs(method), run.seed);
    write_run_file(dir, run);
    std::ofstream(dir / "generations.csv") << kCsvHeader;
  }
  const ev::Method method = ev::method_from_name(run.method);
  gait::GaitSetup setup = gait::load_gait_setup(method, run.config_dir);

  const dds::DdsOptions dds_options = dds::for_component(dds_in, "taugait evolution", "evolution");
  dds::Participant participant(dds_options);
  dds::Writer<msg::RunProgress> progress(participant, msg::kRunProgressTopic);
  dds::Writer<msg::Champion> champion_writer(participant, msg::kChampionTopic);
  std::unique_ptr<ev::BatchEvaluator> evaluator, remote;
  DdsEvaluator* dds_evaluator = nullptr;
  ev::BestVerifiedEvaluator* verifier = nullptr;
  if (run.local) {
    evaluator = std::make_unique<ev::ThreadPoolEvaluator>(gait::gait_evaluator(setup), o.threads);
  } else {
    DispatchSettings ds;
    ds.run_id = run.run_id;
    ds.method = run.method;
    ds.trial_duration = setup.sim.trial.duration;
    ds.control_rate = setup.sim.trial.control_rate;
    ds.setup_fingerprint = gait::setup_fingerprint(run.config_dir);
    ds.max_fitness = sim::max_plausible_fitness(setup.sim.trial);
    auto d = std::make_unique<DdsEvaluator>(participant, ds);
    dds_evaluator = d.get();
    remote = std::move(d);
    // The generation's best is scored again here before evolution ranks it or records it.
    auto v = std::make_unique<ev::BestVerifiedEvaluator>(
        *remote, gait::gait_evaluator(setup), [&](std::size_t i, const ev::Outcome& theirs, const ev::Outcome& ours) {
          spdlog::warn(
              "genome {}: the result from worker '{}' (F {:.6f}{}) is not what this service computes "
              "(F {:.6f}{}); the local outcome is used",
              population->genomes()[i].id, dds_evaluator->answered_by(i), theirs.fitness,
              theirs.error.empty() ? "" : ", " + theirs.error, ours.fitness,
              ours.error.empty() ? "" : ", " + ours.error);
        });
    verifier = v.get();
    evaluator = std::move(v);
  }
  // The dispatch's counts and the local re-scoring's, as dispatch.yaml keeps them.
  auto tally = [&] {
    const DispatchCounters& c = dds_evaluator->counters();
    return DispatchTally{c.sent,
                         c.redispatched,
                         c.backups,
                         c.duplicates,
                         c.stale,
                         c.foreign,
                         c.rejected,
                         c.workers_lost,
                         c.mismatched_workers,
                         c.unreachable_workers,
                         verifier->rescored(),
                         verifier->contradicted()};
  };
  spdlog::info("run {}: {} x {} genomes, {}, seed {}, {} evaluation; writing to {}", run.run_id, run.generations,
               run.population, run.method, run.seed, run.local ? "local" : "worker", dir.string());

  auto* shutdown = dds::Shutdown::instance();
  const auto started = std::chrono::steady_clock::now();
  const std::uint32_t first = population->generation();
  double best_ever = population->champion() ? population->champion()->fitness : 0;
  while (population->generation() < run.generations) {
    if (shutdown && shutdown->requested()) break;
    const std::uint32_t g = population->generation();
    if (dds_evaluator) dds_evaluator->set_generation(g);
    const auto t0 = std::chrono::steady_clock::now();
    std::vector<ev::Outcome> outcomes;
    try {
      outcomes = evaluator->evaluate(population->genomes());
    } catch (const dds::ShutdownRequested&) {
      break;  // interrupted mid-generation: the checkpoint stays at the last finished generation
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::vector<double> f, fd, fm, dist;
    int falls = 0, errors = 0;
    for (std::size_t i = 0; i < outcomes.size(); ++i) {
      const auto& out = outcomes[i];
      if (!out.error.empty()) {
        ++errors;
        spdlog::warn("genome {}: {}", population->genomes()[i].id, out.error);
      }
      f.push_back(out.fitness);
      fd.push_back(gait::metric(out, gait::Metric::fitness_distance));
      fm.push_back(gait::metric(out, gait::Metric::fitness_frequency));
      dist.push_back(gait::metric(out, gait::Metric::distance));
      falls += gait::metric(out, gait::Metric::fell) > 0.5;
    }
    // A generation in which no trial could run is no generation: stop before breeding from it,
    // so the checkpoint stays at the last real one and the reason reaches the user.
    if (!outcomes.empty() && errors == static_cast<int>(outcomes.size())) {
      throw ev::InvalidInput(fmt::format(
          "every trial of generation {} failed ({} of {}), e.g. genome {}: {}; the run stops at generation {} "
          "(its checkpoint is kept)",
          g, errors, outcomes.size(), population->genomes()[0].id, outcomes[0].error, g));
    }
    const std::size_t best = static_cast<std::size_t>(std::max_element(f.begin(), f.end()) - f.begin());
    const ev::Genome best_genome = population->genomes()[best];
    const ev::GenerationStats st = population->advance(f);
    // The champion so far, with its fitness parts.
    if (f[best] > best_ever || g == 0) {
      best_ever = std::max(best_ever, f[best]);
      ev::GenomeFile file{best_genome,
                          run.method,
                          {{"fitness", f[best]},
                           {"fitness_distance", fd[best]},
                           {"fitness_frequency", fm[best]},
                           {"distance", dist[best]},
                           {"generation", g}}};
      for (std::size_t leg = 0; leg < gait::kLegMetrics; ++leg)
        file.info["phi_" + std::to_string(leg)] = gait::metric(outcomes[best], gait::leg_metric(leg));
      ev::save_genome(dir / "champion.genome.yaml", file);
      msg::Champion c;
      c.run_id(run.run_id);
      c.generation(g);
      c.fitness(f[best]);
      c.fitness_distance(fd[best]);
      c.fitness_frequency(fm[best]);
      c.distance(dist[best]);
      c.genome(gait::to_msg(best_genome, run.method));
      champion_writer.write(c);
    }
    const Moments mf = moments(f), mfd = moments(fd), mfm = moments(fm), md = moments(dist);
    std::ofstream(dir / "generations.csv", std::ios::app) << fmt::format(
        "{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{:.3f},{:.2f}\n", g, mf.best, mf.mean, mf.stddev,
        mfd.best, mfd.mean, mfd.stddev, mfm.best, mfm.mean, mfm.stddev, md.best, md.mean, falls, errors, st.species,
        st.threshold, st.mean_connections, st.mean_hidden, f.size(), seconds, static_cast<double>(f.size()) / seconds);
    // The row first, then the checkpoint: a crash between the two leaves a row that the resumed
    // run drops and writes again (identically), never a generation without its row.
    ev::save_run_checkpoint(dir, population->config(), population->state());
    if (dds_evaluator) write_dispatch_file(dir, tally());
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    const double per_gen = elapsed / static_cast<double>(g + 1 - first);
    msg::RunProgress p;
    p.run_id(run.run_id);
    p.method(run.method);
    p.generation(g + 1);
    p.generations(run.generations);
    p.population(static_cast<std::uint32_t>(f.size()));
    p.best_fitness(mf.best);
    p.mean_fitness(mf.mean);
    p.stddev_fitness(mf.stddev);
    p.best_fitness_ever(best_ever);
    p.species(st.species);
    p.evaluations_per_second(static_cast<double>(f.size()) / seconds);
    p.elapsed(elapsed);
    p.eta(per_gen * (run.generations - g - 1));
    robot_dds::stamp_now(p.stamp_sec(), p.stamp_nanosec());
    progress.write(p);
    spdlog::info("generation {}/{}: best {:.3f} mean {:.3f} (F_d {:.3f}, F_m {:.3f}), {} species, {:.1f} evaluations/s",
                 g + 1, run.generations, mf.best, mf.mean, mfd.best, mfm.best, st.species,
                 static_cast<double>(f.size()) / seconds);
  }
  if (o.plot) run_plot_script("plot_run.py", dir, dir / "plot.log");
  const bool complete = population->generation() >= run.generations;
  if (dds_evaluator) {
    const DispatchTally t = tally();
    write_dispatch_file(dir, t);
    spdlog::info(
        "dispatch: {} requests, {} re-dispatched, {} backup copies, {} duplicate and {} stale results ignored, {} for "
        "other runs, {} implausible results rejected, {} workers lost, {} with other configs, {} unreachable; {} best "
        "results re-scored here, {} contradicted (dispatch.yaml)",
        t.sent, t.redispatched, t.backups, t.duplicates, t.stale, t.foreign, t.rejected, t.workers_lost,
        t.mismatched_workers, t.unreachable_workers, t.rescored, t.contradicted);
  }
  spdlog::info("{} run {} at generation {}; best fitness {:.3f}; see {}", complete ? "finished" : "stopped", run.run_id,
               population->generation(), best_ever, dir.string());
  // Give the latched samples a moment to reach late readers (e.g. `taugait evolve`).
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  return complete ? 0 : 130;
}

}  // namespace taugait::evolution_service
