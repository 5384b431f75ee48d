#include <taugait/experiment/paper_claims.hpp>

#include <fmt/format.h>

#include <cmath>
#include <limits>

namespace taugait::experiment {

namespace {

// A gait measure, or NaN for a champion with fewer than two moving legs (no gait to measure).
double of_gait(const Coordination& c, double value) {
  return c.valid ? value : std::numeric_limits<double>::quiet_NaN();
}

}  // namespace

std::vector<double> method_values(const StudyAnalysis& a, const std::string& method, const RunMeasure& m) {
  std::vector<double> v;
  for (const auto& r : a.runs)
    if (r.run.method == method && !std::isnan(m(r))) v.push_back(m(r));
  return v;
}

double champion_hips_phase_shift(const RunAnalysis& run) {
  return of_gait(run.champion.proximal, run.champion.proximal.phase_shift());
}

std::vector<PaperClaim> paper_claims(const StudyPlan& plan) {
  const std::size_t tail = tail_generations(plan.generations);
  const std::string last_gens = tail == 1 ? "the last generation" : fmt::format("the last {} generations", tail);
  std::vector<PaperClaim> rows;
  auto add = [&rows](const char* key, std::string claim, const char* paper, RunMeasure measure) -> PaperClaim& {
    PaperClaim& c = rows.emplace_back();
    c.key = key, c.claim = std::move(claim), c.paper = paper, c.measure = std::move(measure);
    return c;
  };
  add("last20_mean", "mean F of the population over " + last_gens, "≈ 5 for both, no major difference",
      [](const RunAnalysis& r) { return r.last20_mean; })
      .primary_when = "last20_mean";
  add("final_mean", "mean F of the population, last generation", "≈ 5 for both, no major difference",
      [](const RunAnalysis& r) { return r.final_mean; });
  add("final_best", "best F, last generation", "≈ 10 (maximal performance)", [](const RunAnalysis& r) {
    return r.final_best;
  }).primary_when = "final_best";
  add("champion_fitness", "champion F (best of the run)", "≈ 10",
      [](const RunAnalysis& r) { return r.champion.fitness; });
  add("final_fall_percent", "trials that fell, last generation (%)", "not reported", [](const RunAnalysis& r) {
    return 100 * r.final_fall_fraction;
  }).format = "{:.1f}";
  add("champion_distance", "champion distance (m)", "–", [](const RunAnalysis& r) { return r.champion.distance; });
  {
    PaperClaim& c = add("small_delay_percent",
                        fmt::format("τ champions' delays that are small (≤ {} tick = {:.2f} ms)", kSmallDelayTicks,
                                    1000.0 / 160 * kSmallDelayTicks),
                        "25 %", [](const RunAnalysis& r) { return 100 * r.champion.small_delay_fraction; });
    c.format = "{:.1f}", c.unit = " %", c.columns = PaperClaim::Columns::tau_only;
  }
  {
    PaperClaim& c =
        add("mean_large_delay_ms", "τ champions' mean of the other delays (ms)", "37.5 ms, roughly Gaussian",
            [](const RunAnalysis& r) { return r.champion.mean_large_delay_ms; });
    c.format = "{:.1f}", c.columns = PaperClaim::Columns::tau_only;
  }
  add("negative_weight_percent", "champions' inhibitory (negative) weights, %",
      "HyperNEAT mostly inhibitory, τ mostly excitatory",
      [](const RunAnalysis& r) { return 100 * r.champion.negative_fraction; })
      .format = "{:.1f}";
  add("mean_weight", "champions' mean weight", "no significant difference", [](const RunAnalysis& r) {
    return r.champion.mean_weight;
  }).format = "{:.4f}";
  add("hips_phase_shift", "gait phase shift 1 − R, hips (0 = legs in phase)",
      "HyperNEAT in phase, τ phase-shifted (by eye)", champion_hips_phase_shift);
  // The same measure over each run's final population's best genomes; runs that kept no
  // checkpoint have none.
  add("top_hips_phase_shift",
      fmt::format("gait phase shift 1 − R, hips: mean over the moving ones of the final population's best {}",
                  kTopGenomes),
      "HyperNEAT in phase, τ phase-shifted (by eye)",
      [](const RunAnalysis& r) { return r.top_genomes ? r.top_phase_shift : std::numeric_limits<double>::quiet_NaN(); })
      .eligible = [](const RunAnalysis& r) { return r.top_genomes > 0; };
  add("hips_mean_lag", "mean lag between legs, hips (cycles; 0.5 = anti-phase)", "–",
      [](const RunAnalysis& r) { return of_gait(r.champion.proximal, r.champion.proximal.mean_pair_lag); });
  add("knees_phase_shift", "gait phase shift 1 − R, knees", "–",
      [](const RunAnalysis& r) { return of_gait(r.champion.distal, r.champion.distal.phase_shift()); });
  add("gait_frequency", "dominant gait frequency (Hz)", "target 1.32 Hz (F_m)",
      [](const RunAnalysis& r) { return of_gait(r.champion.proximal, r.champion.proximal.frequency); });
  return rows;
}

}  // namespace taugait::experiment
