// Cells of the study reports' comparison tables, one value per run on each side.
#pragma once

#include <string>
#include <vector>

namespace taugait::experiment {

// The name a reader knows a method by ("τ-HyperNEAT"), and its one-letter form ("τ").
std::string label(const std::string& method);
std::string short_label(const std::string& method);

// "mean ± std" in `format`, "–" for no values.
std::string mean_std(const std::vector<double>& v, const char* format = "{:.3f}");
// The two-sided Mann-Whitney U test of a against b: "U = .., p = .. (exact; n = .., ..)".
std::string test_cell(const std::vector<double>& a, const std::vector<double>& b);
// How big the difference is and how sure we are: Cliff's delta, the Hodges-Lehmann shift with its
// distribution-free interval, a bootstrap interval of the difference of means, and Noether's runs
// per method for 80 % power at the observed effect. A metric every run shares says so instead.
std::string effect_cell(const std::vector<double>& a, const std::vector<double>& b);
// The two-sided Mann-Whitney p of a against b, or NaN when there is nothing to test (a side has
// no values, or every value of both is the same): such a row does not count among the tests that
// a multiple-comparison adjustment spreads alpha over.
double rank_test_p(const std::vector<double>& a, const std::vector<double>& b);
// `test` followed by "; Holm p = .." when `adjusted` is a number, else `test` unchanged.
std::string with_holm(const std::string& test, double adjusted);

}  // namespace taugait::experiment
