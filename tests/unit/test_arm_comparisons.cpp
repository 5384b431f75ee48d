// A study of three or more arms: the first arm against each other arm is the primary family,
// Holm-adjusted over exactly those comparisons; the other pairs are reported and never a finding.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <taugait/experiment/arm_comparisons.hpp>
#include <taugait/experiment/rank_sum_test.hpp>

namespace ex = taugait::experiment;

namespace {

ex::RunAnalysis run(const std::string& method, std::uint32_t index, double last20_mean) {
  ex::RunAnalysis r;
  r.run.method = method;
  r.run.index = index;
  r.last20_mean = last20_mean;
  r.last20_species = 5, r.final_best = 10, r.final_fall_fraction = 0.25;
  return r;
}

// τ-zero and τ-HyperNEAT overlap; every HyperNEAT run is above every other run.
ex::StudyAnalysis three_arms() {
  ex::StudyAnalysis a;
  a.plan.methods = {"tau-zero", "tau-hyperneat", "hyperneat"};
  for (std::uint32_t k = 1; k <= 5; ++k) {
    a.runs.push_back(run("tau-zero", k, k));
    a.runs.push_back(run("tau-hyperneat", k, k + 0.5));
    a.runs.push_back(run("hyperneat", k, k + 5.0));
  }
  a.runs.push_back(run("tau-zero", 6, std::nan("")));  // a run without the measure takes no part
  return a;
}

const ex::RunMeasure last20 = [](const ex::RunAnalysis& r) { return r.last20_mean; };

}  // namespace

TEST(ArmComparisons, TheFirstArmAgainstEachOtherIsOneHolmFamilyAndTheRestIsSecondary) {
  const auto cs = ex::compare_arms(three_arms(), last20);
  ASSERT_EQ(cs.size(), 3u);
  EXPECT_EQ(cs[0].reference + "/" + cs[0].other, "tau-zero/tau-hyperneat");
  EXPECT_EQ(cs[1].reference + "/" + cs[1].other, "tau-zero/hyperneat");
  EXPECT_EQ(cs[2].reference + "/" + cs[2].other, "tau-hyperneat/hyperneat");
  EXPECT_TRUE(cs[0].primary && cs[1].primary);
  EXPECT_FALSE(cs[2].primary);
  EXPECT_EQ(cs[0].reference_values.size(), 5u) << "the NaN run is left out";

  const double p_apart = ex::mann_whitney_u(cs[1].reference_values, cs[1].other_values).p_two_sided;
  EXPECT_DOUBLE_EQ(p_apart, 2.0 / 252.0);  // 5 vs 5, every pair ordered: exact
  const double p_overlap = ex::mann_whitney_u(cs[0].reference_values, cs[0].other_values).p_two_sided;
  EXPECT_EQ(cs[0].p, p_overlap);
  // Holm over two (not three) tests: the secondary comparison's tiny p is not in the family.
  EXPECT_DOUBLE_EQ(cs[1].holm, 2 * p_apart);
  EXPECT_DOUBLE_EQ(cs[0].holm, std::max(2 * p_apart, std::min(1.0, p_overlap)));
  EXPECT_TRUE(std::isnan(cs[2].holm));
  EXPECT_LT(cs[2].p, 0.05);

  EXPECT_FALSE(cs[0].finding());
  EXPECT_TRUE(cs[1].finding());
  EXPECT_FALSE(cs[2].finding()) << "a secondary comparison is never a finding, however small its p";
}

TEST(ArmComparisons, TheSectionNamesTheFindingItsDirectionAndEachArm) {
  const std::string md = ex::arm_comparisons_section(three_arms(), ex::compare_arms(three_arms(), last20), last20,
                                                     "mean F over the last 20 generations");
  EXPECT_NE(md.find("Holm over these 2 comparisons"), std::string::npos) << md;
  EXPECT_NE(md.find("Findings: τ-zero below HyperNEAT.\n"), std::string::npos) << md;
  EXPECT_NE(md.find("| τ-HyperNEAT vs HyperNEAT | secondary |"), std::string::npos) << md;
  EXPECT_NE(md.find("never (secondary)"), std::string::npos) << md;
  EXPECT_NE(md.find("| τ-zero | 5 | 3.000 ± 1.581 | 3.000 | 5.00 ± 0.00 | 10.000 ± 0.000 | 25.0 ± 0.0 |"),
            std::string::npos)
      << md;
}

TEST(ArmComparisons, NoFindingIsSaidWhenTheFamilyHasNone) {
  ex::StudyAnalysis a = three_arms();
  for (auto& r : a.runs)
    if (r.run.method == "hyperneat") r.last20_mean -= 4.75;  // now overlapping too
  const std::string md = ex::arm_comparisons_section(a, ex::compare_arms(a, last20), last20, "the endpoint");
  EXPECT_NE(md.find("Findings: none of the primary comparisons."), std::string::npos) << md;
}

TEST(ArmComparisons, TheCsvHasOneRowPerComparisonWithEveryColumn) {
  const auto file = std::filesystem::path(::testing::TempDir()) / "arm_comparisons.csv";
  ex::write_arm_comparisons_csv(file, ex::compare_arms(three_arms(), last20));
  std::ifstream in(file);
  std::string header, line;
  std::getline(in, header);
  const auto columns = [](const std::string& s) { return std::count(s.begin(), s.end(), ',') + 1; };
  EXPECT_EQ(columns(header), 18);
  int rows = 0;
  while (std::getline(in, line)) {
    ++rows;
    EXPECT_EQ(columns(line), 18) << line;
  }
  EXPECT_EQ(rows, 3);
}
