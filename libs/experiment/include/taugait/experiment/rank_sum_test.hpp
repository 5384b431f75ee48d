// The Mann-Whitney U (Wilcoxon rank-sum) test of two independent samples: no normality assumed,
// which matters with five runs per method. Exact when the pooled sample has at most
// `exact_max_total` values: the permutation distribution of the rank sum, ties as mid-ranks,
// counted over every split of the pooled values by dynamic programming (the number of splits
// with each doubled rank sum), so ties are exact too. Larger samples get the normal
// approximation with tie and continuity corrections, and method() says so.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace taugait::experiment {

struct RankSumTest {
  std::size_t n1 = 0, n2 = 0;
  double u = 0;            // U of the first sample: pairs (a_i, b_j) with a_i > b_j, ties count 1/2
  double p_two_sided = 1;  // P(|U - n1 n2 / 2| >= observed) under H0
  double effect = 0.5;     // U / (n1 n2): P(a > b) + P(a = b) / 2
  bool exact = false;
  std::string method() const;  // "Mann-Whitney U, exact" / "..., normal approximation"
};

// Throws std::invalid_argument if a sample is empty or holds a non-finite value.
RankSumTest mann_whitney_u(const std::vector<double>& a, const std::vector<double>& b,
                           std::size_t exact_max_total = 100);

// The exact test's smallest two-sided p: both extreme splits out of C(n1 + n2, n1), ties aside.
double smallest_two_sided_p(std::size_t n1, std::size_t n2);

struct Summary {
  std::size_t n = 0;
  double mean = 0, stddev = 0;  // stddev: sample (n - 1); 0 for n < 2
  double min = 0, max = 0;
};
Summary summarize(const std::vector<double>& v);
// The middle value, or the mean of the two middle values; 0 for no values.
double median(std::vector<double> v);

}  // namespace taugait::experiment
