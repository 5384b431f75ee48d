// The claims table of report.md as data: each row reads the per-run quantity it names, in the unit
// it names, and a run without that quantity (no gait, no final population) gives no value.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <set>

#include <taugait/experiment/paper_claims.hpp>

namespace ex = taugait::experiment;

namespace {

struct RowCase {
  const char* key;
  std::function<void(ex::RunAnalysis&)> set;  // gives the quantity a distinctive value
  double expected;                            // what the row's measure reads then
  bool needs_gait = false;                    // NaN when the champion's hips do not move
};

void moving_gait(ex::Coordination& c) {
  c.valid = true;
  c.frequency = 1.25, c.synchrony = 0.75, c.mean_pair_lag = 0.375;
}

const std::vector<RowCase>& row_cases() {
  static const std::vector<RowCase> cases = {
      {"last20_mean", [](ex::RunAnalysis& r) { r.last20_mean = 4.5; }, 4.5},
      {"final_mean", [](ex::RunAnalysis& r) { r.final_mean = 3.25; }, 3.25},
      {"final_best", [](ex::RunAnalysis& r) { r.final_best = 9.5; }, 9.5},
      {"champion_fitness", [](ex::RunAnalysis& r) { r.champion.fitness = 8.75; }, 8.75},
      {"final_fall_percent", [](ex::RunAnalysis& r) { r.final_fall_fraction = 0.125; }, 12.5},
      {"champion_distance", [](ex::RunAnalysis& r) { r.champion.distance = 1.0625; }, 1.0625},
      {"small_delay_percent", [](ex::RunAnalysis& r) { r.champion.small_delay_fraction = 0.25; }, 25},
      {"mean_large_delay_ms", [](ex::RunAnalysis& r) { r.champion.mean_large_delay_ms = 37.5; }, 37.5},
      {"negative_weight_percent", [](ex::RunAnalysis& r) { r.champion.negative_fraction = 0.625; }, 62.5},
      {"mean_weight", [](ex::RunAnalysis& r) { r.champion.mean_weight = -0.0625; }, -0.0625},
      {"hips_phase_shift", [](ex::RunAnalysis& r) { moving_gait(r.champion.proximal); }, 0.25, true},
      {"top_hips_phase_shift",
       [](ex::RunAnalysis& r) { r.top_genomes = 10, r.top_with_gait = 3, r.top_phase_shift = 0.4375; }, 0.4375},
      {"hips_mean_lag", [](ex::RunAnalysis& r) { moving_gait(r.champion.proximal); }, 0.375, true},
      {"knees_phase_shift", [](ex::RunAnalysis& r) { moving_gait(r.champion.distal); }, 0.25, true},
      {"gait_frequency", [](ex::RunAnalysis& r) { moving_gait(r.champion.proximal); }, 1.25, true},
  };
  return cases;
}

const ex::PaperClaim& claim(const std::string& key) {
  static const std::vector<ex::PaperClaim> claims = ex::paper_claims(ex::StudyPlan{});
  for (const auto& c : claims)
    if (c.key == key) return c;
  throw std::out_of_range("no claim row '" + key + "'");
}

class ClaimRow : public ::testing::TestWithParam<RowCase> {};

TEST_P(ClaimRow, ReadsItsQuantityAndOnlyIt) {
  const RowCase& rc = GetParam();
  const ex::PaperClaim& c = claim(rc.key);
  EXPECT_FALSE(c.claim.empty());
  EXPECT_FALSE(c.paper.empty());
  ex::RunAnalysis run;
  run.champion.fitness = 0, run.last20_mean = 0;
  const double before = c.measure(run);
  rc.set(run);
  EXPECT_DOUBLE_EQ(c.measure(run), rc.expected);
  // The quantity was untouched before: the measure reads what the setter changed (a row that read
  // another field would give the same value twice).
  if (!std::isnan(before)) {
    EXPECT_NE(before, rc.expected);
  }
  if (rc.needs_gait) {
    EXPECT_TRUE(std::isnan(before)) << "a champion without a gait must give no value";
  }
}

INSTANTIATE_TEST_SUITE_P(EveryRow, ClaimRow, ::testing::ValuesIn(row_cases()),
                         [](const auto& row) { return std::string(row.param.key); });

TEST(PaperClaims, EveryRowHasACaseAndTheOrderIsTheReportsOrder) {
  const auto claims = ex::paper_claims(ex::StudyPlan{});
  ASSERT_EQ(claims.size(), row_cases().size());
  for (std::size_t i = 0; i < claims.size(); ++i) EXPECT_EQ(claims[i].key, row_cases()[i].key) << i;
}

TEST(PaperClaims, TheEndpointRowsAreTheEndpointsTheirPlansName) {
  std::set<std::string> endpoints;
  for (const auto& c : ex::paper_claims(ex::StudyPlan{}))
    if (!c.primary_when.empty()) endpoints.insert(c.primary_when);
  // robust_top10 has no row: `experiment robustness` reports it, and every row here is secondary.
  EXPECT_EQ(endpoints, (std::set<std::string>{"last20_mean", "final_best"}));
  EXPECT_EQ(claim("last20_mean").primary_when, "last20_mean");
  EXPECT_EQ(claim("final_best").primary_when, "final_best");
}

TEST(PaperClaims, TheTauRowsAreTauOnlyAndTheFinalPopulationRowSaysWhichRunsKeptOne) {
  using Columns = ex::PaperClaim::Columns;
  for (const auto& c : ex::paper_claims(ex::StudyPlan{}))
    EXPECT_EQ(c.columns == Columns::tau_only, c.key == "small_delay_percent" || c.key == "mean_large_delay_ms")
        << c.key;
  const ex::PaperClaim& top = claim("top_hips_phase_shift");
  ASSERT_TRUE(top.eligible);
  ex::RunAnalysis without;
  EXPECT_FALSE(top.eligible(without));
  EXPECT_TRUE(std::isnan(top.measure(without)));
}

TEST(PaperClaims, TheTailOfGenerationsIsThePlans) {
  ex::StudyPlan plan;
  plan.generations = 100;
  EXPECT_EQ(ex::paper_claims(plan).front().claim, "mean F of the population over the last 20 generations");
  plan.generations = 1;
  EXPECT_EQ(ex::paper_claims(plan).front().claim, "mean F of the population over the last generation");
}

}  // namespace
