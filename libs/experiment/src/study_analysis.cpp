#include <taugait/experiment/study_analysis.hpp>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>

#include <taugait/config/config_set.hpp>
#include <taugait/errors/errors.hpp>
#include <taugait/evolution/serialization.hpp>
#include <taugait/evolution/substrate.hpp>
#include <taugait/experiment/csv_table.hpp>
#include <taugait/experiment/rank_sum_test.hpp>
#include <taugait/gait/gait.hpp>
#include <taugait/gait/score.hpp>
#include <taugait/sim/signals_csv.hpp>
#include <taugait/sim/sim_config.hpp>

namespace taugait::experiment {

namespace fs = std::filesystem;
namespace ev = evolution;

namespace {

// A coordination measure in the CSVs: nan for a champion whose legs do not move (no gait).
double gait_measure(const Coordination& c, double value) {
  return c.valid ? value : std::numeric_limits<double>::quiet_NaN();
}

using Table = std::vector<NumberRow>;

Table read_csv(const fs::path& file) {
  return read_csv_table(file).rows;
}

std::vector<std::vector<double>> leg_signals(const sim::TrialSignals& s, const std::size_t (&joint)[kLegs]) {
  std::vector<std::vector<double>> legs(kLegs);
  for (std::size_t k = 0; k < kLegs; ++k)
    for (const auto& c : s.command) legs[k].push_back(c[joint[k]]);
  return legs;
}

void write_signals(const fs::path& file, const sim::TrialSignals& s, const sim::RobotModel& model) {
  std::ofstream out(file);
  std::vector<std::string> names;
  for (const auto& j : model.joints) names.push_back(j.name);
  sim::write_signals_csv(out, s, names);
}

std::string coordination_row(const RunAnalysis& r, const char* signal, const Coordination& c) {
  std::string row = fmt::format("{},{},{},{},{},{},{},{}", r.run.method, r.run.index, signal, c.valid ? 1 : 0,
                                c.frequency, c.synchrony, c.phase_shift(), c.mean_pair_lag);
  for (double lag : c.pair_lag) row += std::isnan(lag) ? std::string(",") : fmt::format(",{}", lag);
  for (std::size_t k = 0; k < kLegs; ++k) row += fmt::format(",{},{}", c.amplitude[k], c.phase[k]);
  return row + "\n";
}

}  // namespace

namespace {
// Finished: its newest checkpoint says so, or, in a study kept without checkpoints (committed
// results keep generations.csv and the champion), generations.csv has every generation.
bool run_finished(const fs::path& run_dir, std::uint32_t generations) {
  if (ev::has_run_checkpoint(run_dir)) return finished_generations(run_dir) >= generations;
  const fs::path csv = run_dir / "generations.csv";
  if (!fs::exists(run_dir / "champion.genome.yaml") || !fs::exists(csv)) return false;
  return read_csv(csv).size() >= generations;
}
}  // namespace

BestChampion best_champion(const StudyAnalysis& a, const std::string& method) {
  BestChampion b;
  std::vector<const RunAnalysis*> runs;
  for (const auto& r : a.runs)
    if (r.run.method == method) runs.push_back(&r);
  if (runs.empty()) return b;
  b.fitness = runs.front()->champion.fitness;
  for (const auto* r : runs) b.fitness = std::max(b.fitness, r->champion.fitness);
  std::vector<const RunAnalysis*> at_best;
  for (const auto* r : runs)
    if (r->champion.fitness == b.fitness) at_best.push_back(r);
  b.shown = *std::min_element(at_best.begin(), at_best.end(), [](const auto* x, const auto* y) {
    return std::pair(x->champion.generation, x->run.index) < std::pair(y->champion.generation, y->run.index);
  });
  for (const auto* r : at_best)
    if (r != b.shown) b.tied.push_back(r);
  return b;
}

std::vector<ScoredGenome> final_population_best(const StudyRun& run, const ev::GenomeEvaluator& evaluate, std::size_t k,
                                                unsigned threads) {
  if (k == 0 || !ev::has_run_checkpoint(run.dir)) return {};
  const auto population = ev::load_run_checkpoint(run.dir).checkpoint.state.genomes;
  ev::ThreadPoolEvaluator pool(evaluate, threads);
  const std::vector<ev::Outcome> scored = pool.evaluate(population);
  std::vector<std::size_t> order(population.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    if (scored[a].fitness != scored[b].fitness) return scored[a].fitness > scored[b].fitness;
    return population[a].id < population[b].id;
  });
  std::vector<ScoredGenome> best;
  for (std::size_t i = 0; i < k && i < order.size(); ++i)
    best.push_back({population[order[i]], scored[order[i]].fitness});
  return best;
}

RunTail read_run_tail(const fs::path& run_dir) {
  const fs::path csv = run_dir / "generations.csv";
  const Table rows = read_csv(csv);
  if (rows.empty()) throw BadInput("'" + csv.string() + "' has no generations");
  RunTail t;
  t.final_best = at(rows.back(), "best_fitness", csv);
  // The last 20 generations (or all, in a shorter run): the primary endpoint and the speciation.
  const std::size_t tail = tail_generations(rows.size());
  std::vector<double> fitness, species;
  for (std::size_t i = rows.size() - tail; i < rows.size(); ++i) {
    fitness.push_back(at(rows[i], "mean_fitness", csv));
    species.push_back(at(rows[i], "species", csv));
  }
  t.last20_mean = tail_mean(fitness);
  t.last20_species = tail_mean(species);
  return t;
}

namespace {
// The generations.csv columns averaged across runs, per method and generation.
const std::vector<std::string> kAcrossRuns = {"best_fitness", "mean_fitness", "mean_fd",
                                              "mean_fm",      "best_fd",      "best_fm"};
// Per method and generation, the runs' values of kAcrossRuns.
using ByGeneration = std::map<std::string, std::map<std::uint32_t, std::map<std::string, std::vector<double>>>>;

// A run's numbers from its generations.csv; its values per generation go into `by_generation`.
RunAnalysis read_run_generations(const StudyRun& run, bool capped, ByGeneration& by_generation) {
  RunAnalysis r;
  r.run = run;
  const fs::path csv = run.dir / "generations.csv";
  const Table rows = read_csv(csv);
  if (rows.empty()) throw BadInput("'" + csv.string() + "' has no generations");
  r.generations = static_cast<std::uint32_t>(rows.size());
  const RunTail tail_values = read_run_tail(run.dir);
  r.final_best = tail_values.final_best;
  r.final_mean = at(rows.back(), "mean_fitness", csv);
  r.final_fd_mean = at(rows.back(), "mean_fd", csv);
  r.final_fm_mean = at(rows.back(), "mean_fm", csv);
  r.final_fall_fraction = at(rows.back(), "falls", csv) / std::max(1.0, at(rows.back(), "evaluations", csv));
  r.last20_mean = tail_values.last20_mean;
  r.last20_species = tail_values.last20_species;
  r.final_hidden = at(rows.back(), "mean_hidden", csv);
  r.final_connections = at(rows.back(), "mean_connections", csv);
  for (const auto& row : rows) {
    if (capped && r.first_at_ceiling < 0 && at(row, "best_fitness", csv) >= 10 - 1e-9)
      r.first_at_ceiling = static_cast<int>(at(row, "generation", csv));
    r.evaluation_seconds += at(row, "seconds", csv);
    auto& g = by_generation[run.method][static_cast<std::uint32_t>(at(row, "generation", csv))];
    for (const auto& k : kAcrossRuns) g[k].push_back(at(row, k, csv));
  }
  return r;
}

// The champion's decoded network: its links (one champion_links.csv row each), weights and delays.
void summarise_links(ChampionSummary& c, const StudyRun& run, const ev::Genome& genome, ev::Method method,
                     const gait::GaitSetup& setup, std::ostream& links) {
  const ev::SubstrateSpec spec = ev::decode(genome, method, setup.layout);
  std::vector<double> weights, delays_ms;
  std::size_t small = 0;
  double large_sum = 0;
  const double tick_ms = 1000.0 / setup.layout.tick_rate;
  auto add_links = [&](const std::vector<ev::SubstrateLink>& layer, const char* name) {
    for (const auto& l : layer) {
      weights.push_back(l.weight);
      links << fmt::format("{},{},{},{},{},{},{},{}\n", run.method, run.index, name, l.source, l.target, l.weight,
                           l.delay, l.delay * tick_ms);
      if (method != ev::Method::tau_hyperneat) continue;
      delays_ms.push_back(l.delay * tick_ms);
      if (l.delay <= kSmallDelayTicks)
        ++small;
      else
        large_sum += l.delay * tick_ms;
    }
  };
  add_links(spec.input_hidden, "input_hidden");
  add_links(spec.hidden_output, "hidden_output");
  c.links = weights.size();
  if (!weights.empty()) {
    std::size_t negative = 0;
    for (double w : weights) negative += w < 0;
    c.negative_fraction = static_cast<double>(negative) / static_cast<double>(weights.size());
    c.mean_weight = summarize(weights).mean;
  }
  if (!delays_ms.empty()) {
    c.mean_delay_ms = summarize(delays_ms).mean;
    c.small_delay_fraction = static_cast<double>(small) / static_cast<double>(delays_ms.size());
    const std::size_t large = delays_ms.size() - small;
    c.mean_large_delay_ms = large ? large_sum / static_cast<double>(large) : 0;
  }
}

// The run's champion: its stored score, its network, and its replay (signals and coordination).
void analyse_champion(RunAnalysis& r, const gait::GaitSetup& setup, const fs::path& out, std::ostream& links) {
  const StudyRun& run = r.run;
  const ev::GenomeFile champion = ev::load_genome(run.dir / "champion.genome.yaml");
  const gait::ChampionInfo info = gait::read_champion_info(champion, run.dir / "champion.genome.yaml");
  ChampionSummary& c = r.champion;
  c.fitness = info.score.fitness;
  c.fitness_distance = info.score.fitness_distance;
  c.fitness_frequency = info.score.fitness_frequency;
  c.distance = info.score.distance;
  c.generation = info.generation;
  summarise_links(c, run, champion.genome, ev::method_from_name(run.method), setup, links);
  const sim::TrialResult trial = gait::run_gait_trial(champion.genome, setup, true);
  c.replayed_fitness = trial.fitness;
  if (std::abs(trial.fitness - c.fitness) > 1e-9) {
    spdlog::warn("run {}: the champion replays to F = {} but was scored F = {}", run.id(), trial.fitness, c.fitness);
  }
  write_signals(out / "signals" / (run.id() + ".csv"), *trial.signals, setup.sim.model);
  const double rate = setup.sim.trial.control_rate;
  c.proximal = measure_coordination(leg_signals(*trial.signals, kHip), rate);
  c.distal = measure_coordination(leg_signals(*trial.signals, kKnee), rate);
}

// Coordination is a property of what a run converged to, not of one genome picked by a tie-break:
// the best genomes of the final population, replayed.
void analyse_top_genomes(RunAnalysis& r, const gait::GaitSetup& setup) {
  const double rate = setup.sim.trial.control_rate;
  for (const ScoredGenome& g : final_population_best(r.run, gait::gait_evaluator(setup), kTopGenomes)) {
    const sim::TrialResult t = gait::run_gait_trial(g.genome, setup, true);
    ++r.top_genomes;
    r.top_mean_fitness += t.fitness;
    // A genome whose legs stand still has no gait to measure: it takes no part.
    const Coordination hips = measure_coordination(leg_signals(*t.signals, kHip), rate);
    if (hips.valid) {
      ++r.top_with_gait;
      r.top_phase_shift += hips.phase_shift();
    }
  }
  if (r.top_genomes) r.top_mean_fitness /= static_cast<double>(r.top_genomes);
  r.top_phase_shift = r.top_with_gait ? r.top_phase_shift / static_cast<double>(r.top_with_gait)
                                      : std::numeric_limits<double>::quiet_NaN();
}

void write_runs_csv(const fs::path& file, const std::vector<RunAnalysis>& analysed) {
  std::ofstream runs(file);
  runs << "method,run,seed,generations,final_best,final_mean,final_mean_fd,final_mean_fm,final_fall_fraction,"
          "evaluation_seconds,"
          "champion_fitness,champion_fd,champion_fm,champion_distance,champion_generation,replayed_fitness,links,"
          "negative_fraction,mean_weight,mean_delay_ms,small_delay_fraction,mean_large_delay_ms,"
          "proximal_phase_shift,proximal_mean_lag,distal_phase_shift,distal_mean_lag,gait_frequency,"
          "last20_mean,first_at_ceiling,last20_species,final_hidden,final_connections,top_genomes,top_mean_fitness,"
          "top_phase_shift\n";
  for (const auto& r : analysed) {
    const auto& c = r.champion;
    runs << fmt::format(
        "{},{},{},{},{},{},{},{},{},{:.3f},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},", r.run.method,
        r.run.index, r.run.seed, r.generations, r.final_best, r.final_mean, r.final_fd_mean, r.final_fm_mean,
        r.final_fall_fraction, r.evaluation_seconds, c.fitness, c.fitness_distance, c.fitness_frequency, c.distance,
        c.generation, c.replayed_fitness, c.links, c.negative_fraction, c.mean_weight, c.mean_delay_ms,
        c.small_delay_fraction, c.mean_large_delay_ms, gait_measure(c.proximal, c.proximal.phase_shift()),
        gait_measure(c.proximal, c.proximal.mean_pair_lag), gait_measure(c.distal, c.distal.phase_shift()),
        gait_measure(c.distal, c.distal.mean_pair_lag), gait_measure(c.proximal, c.proximal.frequency));
    runs << fmt::format("{},{},{},{},{},{},{},{}\n", r.last20_mean, r.first_at_ceiling, r.last20_species,
                        r.final_hidden, r.final_connections, r.top_genomes, r.top_mean_fitness, r.top_phase_shift);
  }
}

void write_coordination_csv(const fs::path& file, const std::vector<RunAnalysis>& analysed) {
  std::ofstream coordination(file);
  coordination << "method,run,signal,valid,frequency,synchrony,phase_shift,mean_pair_lag";
  for (std::size_t i = 0; i < kLegs; ++i)
    for (std::size_t j = i + 1; j < kLegs; ++j) coordination << fmt::format(",lag_{}_{}", i, j);
  for (std::size_t k = 0; k < kLegs; ++k) coordination << fmt::format(",amplitude_{},phase_{}", k, k);
  coordination << "\n";
  for (const auto& r : analysed) {
    coordination << coordination_row(r, "proximal", r.champion.proximal)
                 << coordination_row(r, "distal", r.champion.distal);
  }
}

void write_fitness_by_generation(const fs::path& file, const ByGeneration& by_generation) {
  std::ofstream fitness(file);
  fitness << "method,generation,runs";
  for (const auto& k : kAcrossRuns) fitness << ",mean_" << k << ",std_" << k;
  fitness << "\n";
  for (const auto& [method, generations] : by_generation) {
    for (const auto& [g, values] : generations) {
      fitness << fmt::format("{},{},{}", method, g, values.at(kAcrossRuns[0]).size());
      for (const auto& k : kAcrossRuns) {
        const Summary s = summarize(values.at(k));
        fitness << fmt::format(",{},{}", s.mean, s.stddev);
      }
      fitness << "\n";
    }
  }
}
}  // namespace

StudyAnalysis analyse_study(const fs::path& dir) {
  StudyAnalysis a;
  a.plan = read_study_file(dir);
  std::vector<StudyRun> finished;
  for (const StudyRun& run : study_runs(a.plan, dir))
    if (run_finished(run.dir, a.plan.generations)) finished.push_back(run);
  // Nothing to analyse leaves what an earlier analysis wrote as it is.
  if (finished.empty())
    throw BadInput("'" + dir.string() + "' has no finished run (of " + std::to_string(a.plan.generations) +
                   " generations): nothing was analysed or overwritten");
  const fs::path out = dir / "analysis";
  fs::create_directories(out / "signals");
  std::ofstream links(out / "champion_links.csv");
  links << "method,run,layer,source,target,weight,delay_ticks,delay_ms\n";
  ByGeneration by_generation;
  // An uncapped fitness has no ceiling: no run is ever "at" it.
  const bool capped =
      sim::max_plausible_fitness(sim::load_trial_params(config::ConfigSet(a.plan.config_dir).trial().string())) <= 10;
  for (const StudyRun& run : finished) {
    RunAnalysis r = read_run_generations(run, capped, by_generation);
    const gait::GaitSetup setup = gait::load_gait_setup(ev::method_from_name(run.method), a.plan.config_dir);
    analyse_champion(r, setup, out, links);
    analyse_top_genomes(r, setup);
    a.runs.push_back(std::move(r));
  }
  write_runs_csv(out / "runs.csv", a.runs);
  write_coordination_csv(out / "coordination.csv", a.runs);
  write_fitness_by_generation(out / "fitness_by_generation.csv", by_generation);
  return a;
}

}  // namespace taugait::experiment
