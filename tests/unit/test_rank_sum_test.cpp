// The Mann-Whitney U test against values worked out by hand (and checked against the tables).
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include <taugait/experiment/rank_sum_test.hpp>

using taugait::experiment::mann_whitney_u;
using taugait::experiment::summarize;

TEST(RankSumTest, CompleteSeparationOfFiveAndFive) {
  const auto t = mann_whitney_u({1, 2, 3, 4, 5}, {6, 7, 8, 9, 10});
  EXPECT_TRUE(t.exact);
  EXPECT_EQ(t.u, 0);
  EXPECT_DOUBLE_EQ(t.p_two_sided, 2.0 / 252);  // the two extreme splits of C(10, 5)
  EXPECT_EQ(t.effect, 0);
  const auto r = mann_whitney_u({6, 7, 8, 9, 10}, {1, 2, 3, 4, 5});
  EXPECT_EQ(r.u, 25);
  EXPECT_DOUBLE_EQ(r.p_two_sided, 2.0 / 252);
}

TEST(RankSumTest, IdenticalSamplesGivePOne) {
  const auto t = mann_whitney_u({1, 2, 3}, {1, 2, 3});
  EXPECT_EQ(t.u, 4.5);
  EXPECT_DOUBLE_EQ(t.p_two_sided, 1.0);
}

TEST(RankSumTest, SmallExactCase) {
  // a = {1, 3}, b = {2, 4, 5}: U_a = 1 (3 > 2). Of the C(5, 2) = 10 rank pairs the first sample
  // could hold, those with U at least as far from 3 as 1 is are {1,2} (U 0), {1,3} (1), {3,5} (5)
  // and {4,5} (6): p = 4 / 10.
  const auto t = mann_whitney_u({1, 3}, {2, 4, 5});
  EXPECT_EQ(t.u, 1);
  EXPECT_DOUBLE_EQ(t.p_two_sided, 0.4);
}

TEST(RankSumTest, TiesCountHalf) {
  const auto t = mann_whitney_u({1, 2, 2}, {2, 3});
  // pairs: 1<2,1<3; 2=2 (0.5), 2<3; 2=2 (0.5), 2<3 -> U = 1
  EXPECT_DOUBLE_EQ(t.u, 1.0);
}

TEST(RankSumTest, NormalApproximationForLargeSamples) {
  std::vector<double> a, b;
  for (int i = 1; i <= 15; ++i) a.push_back(i);
  for (int i = 16; i <= 30; ++i) b.push_back(i);
  const auto t = mann_whitney_u(a, b);
  EXPECT_FALSE(t.exact);  // C(30, 15) splits are too many
  // mean 112.5, variance 15 * 15 * 31 / 12 = 581.25, z = 112 / 24.109 = 4.6455
  EXPECT_NEAR(t.p_two_sided, 3.39e-6, 0.05 * 3.39e-6);
}

TEST(RankSumTest, ExactAndNormalAgreeRoughlyInTheMiddle) {
  const std::vector<double> a = {1.1, 2.5, 3.3, 7.0, 8.2, 9.9, 4.4}, b = {2.0, 5.5, 6.1, 6.6, 10.5, 11.0, 12.0};
  const auto exact = mann_whitney_u(a, b);
  const auto normal = mann_whitney_u(a, b, 1);
  EXPECT_TRUE(exact.exact);
  EXPECT_FALSE(normal.exact);
  EXPECT_NEAR(exact.p_two_sided, normal.p_two_sided, 0.03);
}

TEST(RankSumTest, RejectsEmptyAndNonFinite) {
  EXPECT_THROW(mann_whitney_u({}, {1}), std::invalid_argument);
  EXPECT_THROW(mann_whitney_u({1}, {std::nan("")}), std::invalid_argument);
}

TEST(Summary, SampleStandardDeviation) {
  const auto s = summarize({2, 4, 4, 4, 5, 5, 7, 9});
  EXPECT_DOUBLE_EQ(s.mean, 5);
  EXPECT_NEAR(s.stddev, std::sqrt(32.0 / 7), 1e-12);
  EXPECT_EQ(s.min, 2);
  EXPECT_EQ(s.max, 9);
  EXPECT_EQ(summarize({3}).stddev, 0);
}
