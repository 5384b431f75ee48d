// Do an evolved τ-HyperNEAT gait's delays matter, and do these delays matter, or would any do?
// Every finished τ-HyperNEAT run's champion is decoded once, then scored with its substrate's
// delays as evolved, all zeroed, shuffled across the links of each stage (the same delays, each
// on another link), and redrawn uniformly over 0..max_delay: at the study's physics and at a finer
// one. Weights, the network and the trial are untouched, so only the delays differ.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <taugait/evolution/random.hpp>
#include <taugait/evolution/substrate.hpp>
#include <taugait/experiment/study.hpp>

namespace taugait::experiment {

enum class DelayAblation { evolved, zeroed, shuffled, redrawn };
inline constexpr const char* kAblationNames[] = {"evolved", "zeroed", "shuffled", "redrawn"};  // by DelayAblation

// `spec` with its delays changed: evolved leaves it as it is; shuffled permutes each stage's
// delays over its links; redrawn gives every link a delay uniform over 0..spec.max_delay. The
// draws come from `rng`, so a seed gives the same substrates in any process.
evolution::SubstrateSpec ablate_delays(evolution::SubstrateSpec spec, DelayAblation how, evolution::Rng& rng);

struct AblationOptions {
  std::size_t shuffles = 100;
  std::size_t redraws = 100;
  std::uint64_t seed = 1;
  int fine_substeps = 6;  // the finer physics: 960 Hz at 160 Hz ticks (0: only the study's)
  unsigned threads = 0;   // 0: one per core
};

struct GenomeAblation {
  StudyRun run;
  std::uint64_t genome_id = 0;
  int substeps = 0;  // physics steps per tick of this row
  double evolved = 0, zeroed = 0;
  std::vector<double> shuffled, redrawn;  // F per draw, in draw order
};

struct StudyAblation {
  StudyPlan plan;
  AblationOptions options;
  int study_substeps = 0;
  std::vector<GenomeAblation> genomes;  // per champion: the study's physics, then the finer one
  std::vector<std::string> left_out;    // "<run>: why" for every τ-HyperNEAT run not assessed
  std::string source_commit;            // the scoring binary's commit, for the report
};

// Scores every finished τ-HyperNEAT run's champion under the ablations and writes
// <study>/ablation/ablation.csv (one row per genome, physics, ablation and draw). BadInput
// when the study has no finished τ-HyperNEAT run.
StudyAblation ablate_study(const std::filesystem::path& study_dir, const AblationOptions& options);
// <study>/ablation/report.md: per physics, each ablation's F against the evolved delays', run by
// run, with an exact sign test over the runs.
std::filesystem::path write_ablation_report(const std::filesystem::path& study_dir, const StudyAblation& a);

// Exact two-sided sign test: of `n` non-tied pairs, `k` fell one way. P(|K - n/2| >= |k - n/2|)
// under K ~ Binomial(n, 1/2); 1 when n is 0.
double sign_test_p(std::size_t k, std::size_t n);

}  // namespace taugait::experiment
