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
#include <taugait/errors/errors.hpp>
#include <taugait/evolution/population.hpp>
#include <taugait/evolution/serialization.hpp>
#include <taugait/evolution/verified_evaluator.hpp>
#include <taugait/evolution_service/dds_evaluator.hpp>
#include <taugait/evolution_service/evolution_run.hpp>
#include <taugait/evolution_service/plot_script.hpp>
#include <taugait/evolution_service/run_directory.hpp>
#include <taugait/gait/evaluation_msg.hpp>
#include <taugait/gait/gait.hpp>
#include <taugait/gait/genome_msg.hpp>
#include <taugait/gait/setup_fingerprint.hpp>
#include <taugait/robot_dds/conversions.hpp>
#include <taugait/sim/sim_config.hpp>

namespace taugait::evolution_service {

namespace fs = std::filesystem;
namespace ev = evolution;

namespace {

// What rt/taugait/run_progress says after generation g (0-based) of a session begun at generation
// `first` and `started`; `seconds` the generation's evaluation took.
msg::RunProgress progress_message(const RunFile& run, const GenerationRecord& r, std::uint32_t g, std::uint32_t first,
                                  std::chrono::steady_clock::time_point started, std::size_t evaluated,
                                  double seconds) {
  const ev::GenerationStats& st = r.stats;
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  const double per_gen = elapsed / static_cast<double>(g + 1 - first);
  msg::RunProgress p;
  p.run_id(run.run_id);
  p.method(run.method);
  p.generation(g + 1);
  p.generations(run.generations);
  p.population(static_cast<std::uint32_t>(evaluated));
  p.best_fitness(st.best);
  p.mean_fitness(st.mean);
  p.stddev_fitness(st.stddev);
  p.best_fitness_ever(r.best_ever);
  p.species(st.species);
  p.evaluations_per_second(static_cast<double>(evaluated) / seconds);
  p.elapsed(elapsed);
  p.eta(per_gen * (run.generations - g - 1));
  robot_dds::stamp_now(p.stamp_sec(), p.stamp_nanosec());
  return p;
}

void log_dispatch(const DispatchTally& t) {
  spdlog::info(
      "dispatch: {} requests, {} re-dispatched, {} backup copies, {} duplicate and {} stale results ignored, {} for "
      "other runs, {} implausible results rejected, {} workers lost, {} with other configs, {} unreachable; {} best "
      "results re-scored here, {} contradicted (dispatch.yaml)",
      t.dispatch.sent, t.dispatch.redispatched, t.dispatch.backups, t.dispatch.duplicates, t.dispatch.stale,
      t.dispatch.foreign, t.dispatch.rejected, t.dispatch.workers_lost, t.dispatch.mismatched_workers,
      t.dispatch.unreachable_workers, t.rescored, t.contradicted);
}

}  // namespace

int run_evolution(const dds::DdsOptions& dds_in, const EvolutionOptions& o) {
  EvolutionRun evolution_run(o);
  const RunFile& run = evolution_run.run();
  const fs::path& dir = evolution_run.dir();
  ev::Population* population = &evolution_run.population();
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
    const auto& span = dds_evaluator->evaluating();
    return DispatchTally{dds_evaluator->counters(),
                         verifier->rescored(),
                         verifier->contradicted(),
                         dds_evaluator->worker_records(),
                         dds_evaluator->listening_since(),
                         span.from,
                         span.until,
                         span.seconds};
  };
  spdlog::info("run {}: {} x {} genomes, {}, seed {}, {} evaluation; writing to {}", run.run_id, run.generations,
               run.population, run.method, run.seed, run.local ? "local" : "worker", dir.string());

  auto* shutdown = dds::Shutdown::instance();
  const auto started = std::chrono::steady_clock::now();
  const std::uint32_t first = population->generation();
  while (!evolution_run.finished()) {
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
    const GenerationRecord r = evolution_run.record(outcomes, seconds);
    for (const std::string& e : r.genome_errors) spdlog::warn("{}", e);
    if (r.new_champion) {
      const ev::GenomeFile& file = *r.new_champion;
      msg::Champion c;
      c.run_id(run.run_id);
      c.generation(g);
      gait::put_score(c, r.new_champion_score);
      c.genome(gait::to_msg(file.genome, run.method));
      champion_writer.write(c);
    }
    if (dds_evaluator) write_dispatch_file(dir, tally());
    progress.write(progress_message(run, r, g, first, started, outcomes.size(), seconds));
    spdlog::info("generation {}/{}: best {:.3f} mean {:.3f} (F_d {:.3f}, F_m {:.3f}), {} species, {:.1f} evaluations/s",
                 g + 1, run.generations, r.stats.best, r.stats.mean, r.fitness_distance.best, r.fitness_frequency.best,
                 r.stats.species, static_cast<double>(outcomes.size()) / seconds);
  }
  if (o.plot) run_plot_script("plot_run.py", dir, dir / "plot.log");
  const bool complete = population->generation() >= run.generations;
  if (dds_evaluator) {
    const DispatchTally t = tally();
    write_dispatch_file(dir, t);
    log_dispatch(t);
  }
  spdlog::info("{} run {} at generation {}; best fitness {:.3f}; see {}", complete ? "finished" : "stopped", run.run_id,
               population->generation(), evolution_run.best_ever(), dir.string());
  // Give the latched samples a moment to reach late readers (e.g. `taugait evolve`).
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  return complete ? 0 : 130;
}

}  // namespace taugait::evolution_service
