// Holm's adjustment against values worked by hand (and the textbook properties it must keep).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include <taugait/experiment/multiple_comparisons.hpp>

using taugait::experiment::holm_adjusted;
using taugait::experiment::holm_adjusted_secondary;

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

TEST(Holm, MatchesAHandWorkedExample) {
  // Sorted: 0.005 x 4 = 0.02; 0.01 x 3 = 0.03; 0.03 x 2 = 0.06; 0.04 x 1 = 0.04 -> max(0.06, 0.04).
  const auto a = holm_adjusted({0.01, 0.04, 0.03, 0.005});
  ASSERT_EQ(a.size(), 4u);
  EXPECT_DOUBLE_EQ(a[0], 0.03);
  EXPECT_DOUBLE_EQ(a[1], 0.06);
  EXPECT_DOUBLE_EQ(a[2], 0.06);
  EXPECT_DOUBLE_EQ(a[3], 0.02);
}

TEST(Holm, CapsAtOneAndKeepsTiesEqual) {
  // 0.2 x 3 = 0.6; 0.2 x 2 = 0.4 -> 0.6; 0.9 x 1 -> 0.9.
  const auto a = holm_adjusted({0.9, 0.2, 0.2});
  EXPECT_DOUBLE_EQ(a[0], 0.9);
  EXPECT_DOUBLE_EQ(a[1], 0.6);
  EXPECT_DOUBLE_EQ(a[2], 0.6);
  const auto capped = holm_adjusted({0.5, 0.6});
  EXPECT_DOUBLE_EQ(capped[0], 1.0);  // 0.5 x 2
  EXPECT_DOUBLE_EQ(capped[1], 1.0);  // the step-down max, not 0.6
}

TEST(Holm, OneTestIsUnchangedAndNoneIsEmpty) {
  EXPECT_DOUBLE_EQ(holm_adjusted({0.0123}).at(0), 0.0123);
  EXPECT_TRUE(holm_adjusted({}).empty());
}

TEST(Holm, NeverBelowTheRawPNorAboveBonferroni) {
  const std::vector<double> p{0.001, 0.2, 0.049, 0.03, 0.5, 0.0002, 0.7};
  const auto a = holm_adjusted(p);
  for (std::size_t i = 0; i < p.size(); ++i) {
    EXPECT_GE(a[i], p[i]);
    EXPECT_LE(a[i], std::min(1.0, static_cast<double>(p.size()) * p[i]));
  }
}

TEST(Holm, ANonProbabilityIsNamed) {
  EXPECT_THAT(
      [&] {
        holm_adjusted({0.1, NAN});
      },
      ThrowsMessage<std::invalid_argument>(HasSubstr("p[1]")))
      << "NaN accepted";
  EXPECT_THROW(holm_adjusted({1.5}), std::invalid_argument);
  EXPECT_THROW(holm_adjusted({-0.1}), std::invalid_argument);
}

TEST(Holm, OnlySecondaryRowsThatTestSomethingFormTheFamily) {
  // Rows: primary 0.001, secondary 0.01, nothing to test, secondary 0.04 -> the family {0.01, 0.04}.
  const auto a = holm_adjusted_secondary({0.001, 0.01, NAN, 0.04}, {true, false, false, false});
  ASSERT_EQ(a.size(), 4u);
  EXPECT_TRUE(std::isnan(a[0]));
  EXPECT_DOUBLE_EQ(a[1], 0.02);  // 0.01 x 2
  EXPECT_TRUE(std::isnan(a[2]));
  EXPECT_DOUBLE_EQ(a[3], 0.04);  // max(0.02, 0.04 x 1)
  EXPECT_THROW(holm_adjusted_secondary({0.1, 0.2}, {false}), std::invalid_argument);
}
