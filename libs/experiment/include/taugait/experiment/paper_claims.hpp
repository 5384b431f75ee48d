// The rows of report.md's "paper's claims vs this study" table, as data: what the seed paper says,
// and the per-run measure of this study that checks it. The report turns each row into cells
// (mean ± std per method, the rank test, effect sizes, Holm); tests pin each row's measure.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include <taugait/experiment/study.hpp>
#include <taugait/experiment/study_analysis.hpp>

namespace taugait::experiment {

// One value per run; NaN when the run has none (e.g. the gait of a robot that stands still).
using RunMeasure = std::function<double(const RunAnalysis&)>;

// One value per finished run of `method`, in run order; a run whose measure is NaN takes no part.
std::vector<double> method_values(const StudyAnalysis& analysis, const std::string& method, const RunMeasure& measure);

// The champion's hips' phase shift 1 - R, or NaN when fewer than two hips move (no gait).
double champion_hips_phase_shift(const RunAnalysis& run);

struct PaperClaim {
  enum class Columns {
    compared,  // both methods' cells and the test between them
    tau_only,  // τ-HyperNEAT's cell only, no test; the row is left out of a study without τ-HyperNEAT
  };
  std::string key;    // stable name (tests and readers refer to a row by it)
  std::string claim;  // the row's first cell
  std::string paper;  // what the paper says
  RunMeasure measure;
  const char* format = "{:.3f}";  // of mean and std
  const char* unit = "";          // after a tau_only cell
  Columns columns = Columns::compared;
  // The runs that can have the measure at all (null: every run). A row with this says how many
  // runs of each method do and how many of those have a value; with no such run it is left out.
  std::function<bool(const RunAnalysis&)> eligible;
  // The study's primary endpoint when the plan names this endpoint (experiment::PrimaryEndpoint).
  std::string primary_when;
};

// The rows in table order. The claim texts name `plan`'s tail of generations.
std::vector<PaperClaim> paper_claims(const StudyPlan& plan);

}  // namespace taugait::experiment
