// A study of more than two arms, analysed as a pre-registration of such a study fixes it: the
// first arm is the reference, and its comparison with each other arm on the primary endpoint is
// one family, Holm-adjusted together (a comparison is a finding only when its Holm p < 0.05).
// Every other pair of arms is secondary: reported with its own p, never a finding.
#pragma once

#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include <taugait/experiment/paper_claims.hpp>
#include <taugait/experiment/study_analysis.hpp>

namespace taugait::experiment {

struct ArmComparison {
  std::string reference, other;                            // effects are reference − other
  std::vector<double> reference_values, other_values;      // one per finished run with a value
  bool primary = false;                                    // the reference is the study's first arm
  double p = std::numeric_limits<double>::quiet_NaN();     // two-sided Mann-Whitney; NaN: nothing to test
  double holm = std::numeric_limits<double>::quiet_NaN();  // over the primary family; NaN when secondary
  bool finding() const { return primary && holm < 0.05; }
};

// Every pair of the plan's arms on `measure`: first arm against each other arm (plan order, the
// primary family, Holm over those with a p), then each remaining pair (plan order, secondary).
std::vector<ArmComparison> compare_arms(const StudyAnalysis& analysis, const RunMeasure& measure);

// The report section "The arms compared": `comparisons` (compare_arms of `measure`) with their
// effect sizes, which are findings, and a per-arm table of the primary endpoint and its context
// (species, the last generation's best F, falls). `endpoint` names the measure in prose.
std::string arm_comparisons_section(const StudyAnalysis& analysis, const std::vector<ArmComparison>& comparisons,
                                    const RunMeasure& measure, const std::string& endpoint);

// The comparisons as CSV, one row each: reference, other, role, the sample sizes and means, U,
// the exact flag, p, Holm p, Cliff's delta, the Hodges-Lehmann shift and its interval, the
// bootstrap interval of the difference of means. Written atomically.
void write_arm_comparisons_csv(const std::filesystem::path& file, const std::vector<ArmComparison>& comparisons);

}  // namespace taugait::experiment
