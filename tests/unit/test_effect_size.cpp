// Effect sizes against values computed independently: by hand, and with Debian's python3-scipy
// 1.10 and numpy (the reference values below come from scipy.stats.mannwhitneyu, numpy.median,
// scipy.stats.bootstrap and scipy.stats.norm.ppf on the same samples).
#include <gtest/gtest.h>

#include <cmath>

#include <taugait/experiment/effect_size.hpp>
#include <taugait/experiment/rank_sum_test.hpp>

using namespace taugait::experiment;

namespace {
const std::vector<double> kA{4.1, 2.9, 3.6, 5.0, 1.9}, kB{2.2, 1.7, 2.6, 3.0, 1.4};
}

TEST(EffectSize, CliffsDeltaByHandAndFromU) {
  EXPECT_DOUBLE_EQ(cliffs_delta({1, 2, 3}, {4, 5}), -1.0);
  EXPECT_DOUBLE_EQ(cliffs_delta({1, 2}, {1, 2}), 0.0);  // ties count for neither side
  EXPECT_DOUBLE_EQ(cliffs_delta(kA, kB), 0.68);         // (20 - 3) / 25
  const RankSumTest t = mann_whitney_u(kA, kB);         // scipy: U = 21.0, p = 0.0952
  EXPECT_DOUBLE_EQ(t.u, 21.0);
  EXPECT_NEAR(t.p_two_sided, 0.09523809523809523, 1e-12);
  EXPECT_NEAR(cliffs_delta(kA, kB), 2 * t.effect - 1, 1e-12);
}

TEST(EffectSize, TheNullDistributionOfUCountsEverySplit) {
  // n1 = n2 = 5: enumerated over all C(10, 5) = 252 splits.
  const std::vector<double> expected{1,  1,  2,  3,  5,  7,  9, 11, 14, 16, 18, 19, 20,
                                     20, 19, 18, 16, 14, 11, 9, 7,  5,  3,  2,  1,  1};
  EXPECT_EQ(mann_whitney_null_counts(5, 5), expected);
  const auto c = mann_whitney_null_counts(2, 3);  // C(5, 2) = 10 splits, U in 0..6
  EXPECT_EQ(c, (std::vector<double>{1, 1, 2, 2, 2, 1, 1}));
}

TEST(EffectSize, HodgesLehmannShiftAndItsDistributionFreeInterval) {
  const ShiftEstimate s = hodges_lehmann(kA, kB);
  EXPECT_NEAR(s.estimate, 1.4, 1e-12);  // numpy.median of the 25 differences
  // k = 3 (P(U <= 2) = 4/252 <= 0.025 < P(U <= 3) = 7/252): the 3rd smallest and 3rd largest.
  EXPECT_NEAR(s.low, -0.3, 1e-12);
  EXPECT_NEAR(s.high, 2.8, 1e-12);
  EXPECT_NEAR(s.coverage, 1 - 8.0 / 252, 1e-12);
  // Too few runs for a 95 % interval: every difference, coverage 1, said so.
  const ShiftEstimate tiny = hodges_lehmann({1, 2}, {0, 5});
  EXPECT_EQ(tiny.coverage, 1.0);
  EXPECT_EQ(tiny.low, -4.0);
  EXPECT_EQ(tiny.high, 2.0);
}

TEST(EffectSize, BootstrapIntervalIsSeededAndAgreesWithScipy) {
  const Interval i = bootstrap_mean_difference(kA, kB, 0.95, 20000, 1);
  // scipy.stats.bootstrap(percentile, 20000 resamples): [0.26, 2.36]; another generator, so close,
  // not equal.
  EXPECT_NEAR(i.low, 0.26, 0.15);
  EXPECT_NEAR(i.high, 2.36, 0.15);
  const Interval again = bootstrap_mean_difference(kA, kB, 0.95, 20000, 1);
  EXPECT_EQ(i.low, again.low);
  EXPECT_EQ(i.high, again.high);
}

TEST(EffectSize, RunsForPowerFollowsNoether) {
  // (z_0.975 + z_0.8)^2 = 7.8489 (scipy.stats.norm.ppf); p = 0.8: 7.8489 / (6 x 0.09) -> 15 per method.
  EXPECT_EQ(runs_for_power(0.8), 15.0);
  EXPECT_EQ(runs_for_power(0.2), 15.0);
  EXPECT_EQ(runs_for_power(0.6), std::ceil(7.848879734349088 / (6 * 0.01)));
  EXPECT_FALSE(runs_for_power(0.5));
}
