// A report tests one primary endpoint and many secondary ones; read one by one at alpha = 0.05,
// a table of a dozen secondary tests shows a "significant" row by chance about half the time.
// Holm's step-down adjustment keeps the family-wise error rate at alpha with no assumption about
// how the tests depend on each other (they share runs), and is never less powerful than
// Bonferroni.
#pragma once

#include <vector>

namespace taugait::experiment {

// Holm-adjusted p-values, in the order given: with p sorted ascending as p_(1) <= ... <= p_(m),
// p~_(i) = max over j <= i of min(1, (m - j + 1) p_(j)). Reject H_i at alpha iff p~_i <= alpha.
// Throws std::invalid_argument for a p outside [0, 1] (NaN included).
std::vector<double> holm_adjusted(const std::vector<double>& p);

// A report table's Holm p per row: the family is every row that is not primary and has a p (NaN:
// the row tests nothing); those rows get their adjusted p, the others NaN. `primary` has one
// entry per row.
std::vector<double> holm_adjusted_secondary(const std::vector<double>& p, const std::vector<bool>& primary);

}  // namespace taugait::experiment
