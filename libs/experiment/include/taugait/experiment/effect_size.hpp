// Effect sizes to go with a rank test, so a study report says how big a difference is and how
// sure we are of it, not only whether p < 0.05:
//  - Cliff's delta: P(a > b) - P(a < b), in [-1, 1] (0 = no tendency either way);
//  - the Hodges-Lehmann shift: the median of all pairwise differences a_i - b_j, with the
//    distribution-free confidence interval from the Mann-Whitney U distribution (Bauer 1972:
//    the k-th smallest and k-th largest difference, k the test's critical count);
//  - a percentile bootstrap interval of the difference of means over runs (seeded: the same
//    data give the same interval);
//  - Noether's sample size: runs per method for a two-sided rank test at alpha to detect the
//    observed P(a > b) with the given power.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

namespace taugait::experiment {

double cliffs_delta(const std::vector<double>& a, const std::vector<double>& b);

struct ShiftEstimate {
  double estimate = 0;       // median of a_i - b_j
  double low = 0, high = 0;  // confidence interval
  double coverage = 0;       // its exact coverage (>= the level asked for) under the shift model
};
// The interval needs n1 n2 large enough for any coverage: with n1 = n2 = 2 no interval below
// 100 % exists, and then low/high are the extreme differences with coverage 1.
ShiftEstimate hodges_lehmann(const std::vector<double>& a, const std::vector<double>& b, double level = 0.95);

struct Interval {
  double low = 0, high = 0;
};
Interval bootstrap_mean_difference(const std::vector<double>& a, const std::vector<double>& b, double level = 0.95,
                                   std::size_t resamples = 10000, std::uint64_t seed = 1);

// nullopt when there is no effect to detect (P(a > b) = 0.5).
std::optional<double> runs_for_power(double p_greater, double alpha = 0.05, double power = 0.8);

// The null distribution of U for sample sizes n1, n2 without ties: count[u] of C(n1 + n2, n1).
std::vector<double> mann_whitney_null_counts(std::size_t n1, std::size_t n2);

}  // namespace taugait::experiment
