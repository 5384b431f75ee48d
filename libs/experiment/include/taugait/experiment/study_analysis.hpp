// What a finished study's runs say, computed from their run directories alone (so it can be
// recomputed at any time): per-generation fitness across runs, each run's champion decoded
// (weights, delays) and replayed in the simulator with its joint signals recorded, and the
// gait-coordination metric of every champion. Writes the CSVs under <study>/analysis/.
#pragma once

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <taugait/evolution/batch_evaluator.hpp>
#include <taugait/evolution/genome.hpp>
#include <taugait/experiment/coordination.hpp>
#include <taugait/experiment/study.hpp>

namespace taugait::experiment {

// Delays at or below this many ticks count as "small" (the paper: "25 % of the delays are small").
inline constexpr std::uint32_t kSmallDelayTicks = 1;

struct ChampionSummary {
  double fitness = 0, fitness_distance = 0, fitness_frequency = 0, distance = 0;
  std::uint32_t generation = 0;
  double replayed_fitness = 0;   // the champion's trial run again here (it must match: determinism)
  std::size_t links = 0;         // expressed substrate connections
  double negative_fraction = 0;  // of expressed weights < 0 (inhibitory)
  double mean_weight = 0;
  double mean_delay_ms = 0;         // tau-HyperNEAT only (0 for HyperNEAT)
  double small_delay_fraction = 0;  // delays <= kSmallDelayTicks
  double mean_large_delay_ms = 0;   // mean of the delays above kSmallDelayTicks
  Coordination proximal;            // legs' hip joints (J1-J4), commanded signals
  Coordination distal;              // legs' knee joints (J5-J8), commanded signals
};

struct RunAnalysis {
  StudyRun run;
  std::uint32_t generations = 0;  // rows of generations.csv
  double final_best = 0, final_mean = 0;
  double final_fd_mean = 0, final_fm_mean = 0;
  double final_fall_fraction = 0;                  // of the last generation's trials
  double evaluation_seconds = 0;                   // sum of the generations' evaluation times
  double last20_mean = 0;                          // population mean F averaged over the last 20 generations
  int first_at_ceiling = -1;                       // first generation whose best F reached the ceiling (10), -1: never
  double last20_species = 0;                       // mean species count over the last 20 generations
  double final_hidden = 0, final_connections = 0;  // mean CPPN hidden nodes / connections, last generation
  ChampionSummary champion;
  // The best kTopGenomes of the final population, not one tie-broken champion (0 genomes when the
  // run kept no checkpoint): their mean F, and the mean of their hips' phase shift 1 - R over the
  // top_with_gait of them whose legs move (NaN when none does: a still robot has no gait).
  std::size_t top_genomes = 0, top_with_gait = 0;
  double top_mean_fitness = 0, top_phase_shift = 0;
};

inline constexpr std::size_t kTopGenomes = 10;

struct ScoredGenome {
  evolution::Genome genome;
  double fitness = 0;
};
// The `k` best genomes of a run's final population: the offspring its last generation left in
// checkpoint.yaml, which no trial has scored yet, so each is scored here (best first, equal F by
// genome id) with `evaluate` (the run's method's gait evaluator). Empty when the run kept no
// checkpoint.
std::vector<ScoredGenome> final_population_best(const StudyRun& run, const evolution::GenomeEvaluator& evaluate,
                                                std::size_t k, unsigned threads = 0);

// The tail the "last 20" numbers average (the primary endpoint, the species): the last 20
// generations, or all of a shorter run's.
inline std::size_t tail_generations(std::size_t generations) {
  return std::min<std::size_t>(20, std::max<std::size_t>(1, generations));
}

// The mean of `values`, summed and then divided once: runs with equal counts get exactly equal
// means, so the rank test sees their tie (adding x / n term by term rounds differently per order).
inline double tail_mean(const std::vector<double>& values) {
  double sum = 0;
  for (double v : values) sum += v;
  return values.empty() ? 0 : sum / static_cast<double>(values.size());
}

// What a run's generations.csv says about its end: the last generation's best F, and the
// population mean F and the species count averaged over the last 20 generations (tail_mean).
// BadInput naming the file when it is missing, empty or malformed.
struct RunTail {
  double final_best = 0, last20_mean = 0, last20_species = 0;
};
RunTail read_run_tail(const std::filesystem::path& run_dir);

struct StudyAnalysis {
  StudyPlan plan;
  std::vector<RunAnalysis> runs;  // finished runs, in study_runs() order
};

// Reads every finished run of the study (all of its generations done), replays the champions and
// writes analysis/{runs,fitness_by_generation,champion_links,coordination}.csv and
// analysis/signals/<run>.csv. BadInput naming the run for a missing or malformed file.
StudyAnalysis analyse_study(const std::filesystem::path& study_dir);

// A method's best champion for the report's figures: among the runs whose champion has the
// highest F, the one found earliest (then the lowest run number); `tied` names the others at
// that F. `shown` is nullptr when the method has no finished run.
struct BestChampion {
  const RunAnalysis* shown = nullptr;
  std::vector<const RunAnalysis*> tied;  // without `shown`
  double fitness = 0;
};
BestChampion best_champion(const StudyAnalysis& analysis, const std::string& method);

// Legs of the Quadratot as joint indices (hip, knee), in servo-ID order: upper left, lower left,
// lower right, upper right; joint 8 is the midline.
inline constexpr std::size_t kLegs = 4;
inline constexpr std::size_t kHip[kLegs] = {0, 2, 4, 6};
inline constexpr std::size_t kKnee[kLegs] = {1, 3, 5, 7};
inline const char* const kLegNames[kLegs] = {"upper left", "lower left", "lower right", "upper right"};

}  // namespace taugait::experiment
