// Two studies' arms of the same method set side by side, on the per-run endpoints both studies
// measured (their robustness/ and analysis/ CSVs): e.g. a random-search baseline against the
// study whose set-up and seeds it shares. Such a comparison is exploratory by construction:
// neither study's pre-registration includes it, the two studies may differ in run count, and
// every row is Holm-adjusted over the whole comparison.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <taugait/experiment/study.hpp>

namespace taugait::experiment {

struct ComparedEndpoint {
  std::string endpoint;      // a column name, e.g. "robust_share"
  std::string what;          // what a reader calls it
  std::string method;        // the arm, in both studies
  std::vector<double> a, b;  // one value per finished run, in run order
  double p = 0;              // two-sided Mann-Whitney (NaN: nothing to test)
  double holm = 0;           // Holm over every row with a p (NaN likewise)
};

struct StudyComparison {
  StudyPlan a, b;
  std::filesystem::path a_dir, b_dir;
  std::vector<ComparedEndpoint> rows;  // per method both studies ran, per endpoint
};

// Reads both studies' robustness/{robust_top10,secondary,robustness}.csv and
// analysis/runs.csv (written by `experiment robustness` and `experiment analyze`). BadInput names
// a missing file or column, and two studies that share no method.
StudyComparison compare_studies(const std::filesystem::path& a, const std::filesystem::path& b);
// <a>/comparison/<b's name>.{md,csv} and <b's name>_runs.csv (every run's value); returns the .md.
std::filesystem::path write_study_comparison(const StudyComparison& c);

}  // namespace taugait::experiment
