#include <taugait/experiment/arm_comparisons.hpp>

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include <taugait/evolution/serialization.hpp>
#include <taugait/experiment/effect_size.hpp>
#include <taugait/experiment/multiple_comparisons.hpp>
#include <taugait/experiment/rank_sum_test.hpp>
#include <taugait/experiment/report_cells.hpp>

namespace taugait::experiment {

namespace {

ArmComparison compared(const StudyAnalysis& a, const RunMeasure& m, const std::string& ref, const std::string& other,
                       bool primary) {
  ArmComparison c{ref, other, method_values(a, ref, m), method_values(a, other, m), primary};
  c.p = rank_test_p(c.reference_values, c.other_values);
  return c;
}

}  // namespace

std::vector<ArmComparison> compare_arms(const StudyAnalysis& a, const RunMeasure& m) {
  const auto& arms = a.plan.methods;
  std::vector<ArmComparison> out;
  for (std::size_t j = 1; j < arms.size(); ++j) out.push_back(compared(a, m, arms[0], arms[j], true));
  for (std::size_t i = 1; i < arms.size(); ++i)
    for (std::size_t j = i + 1; j < arms.size(); ++j) out.push_back(compared(a, m, arms[i], arms[j], false));
  // Holm over the primary comparisons that test something: holm_adjusted_secondary's family is
  // the rows flagged false, so the flags are inverted here.
  std::vector<double> p;
  std::vector<bool> outside_family;
  for (const auto& c : out) p.push_back(c.p), outside_family.push_back(!c.primary);
  const std::vector<double> holm = holm_adjusted_secondary(p, outside_family);
  for (std::size_t k = 0; k < out.size(); ++k) out[k].holm = holm[k];
  return out;
}

namespace {

std::size_t primary_tests(const std::vector<ArmComparison>& cs) {
  return static_cast<std::size_t>(
      std::count_if(cs.begin(), cs.end(), [](const ArmComparison& c) { return c.primary && !std::isnan(c.p); }));
}

std::string holm_cell(const ArmComparison& c) {
  if (!c.primary) return "– (secondary)";
  return std::isnan(c.holm) ? std::string("– (nothing to test)") : fmt::format("{:.3g}", c.holm);
}

// "τ-zero below HyperNEAT": the direction of a finding, by the Hodges-Lehmann shift (the estimate
// that goes with the rank test), not by the means, which one outlying run can turn.
std::string direction(const ArmComparison& c) {
  const double shift = hodges_lehmann(c.reference_values, c.other_values).estimate;
  return fmt::format("{} {} {}", label(c.reference),
                     shift > 0   ? "above"
                     : shift < 0 ? "below"
                                 : "different from (no median shift)",
                     label(c.other));
}

std::string finding_cell(const ArmComparison& c) {
  if (!c.primary) return "never (secondary)";
  return c.finding() ? "**yes: " + direction(c) + "**" : std::string("no");
}

void write_comparisons_table(std::ostringstream& md, const std::vector<ArmComparison>& cs) {
  md << "| comparison | role | reference | other | test | Holm p | finding | effect (reference − other) |\n"
        "|---|---|---|---|---|---|---|---|\n";
  for (const auto& c : cs)
    md << fmt::format("| {} vs {} | {} | {} | {} | {} | {} | {} | {} |\n", label(c.reference), label(c.other),
                      c.primary ? "primary" : "secondary", mean_std(c.reference_values), mean_std(c.other_values),
                      test_cell(c.reference_values, c.other_values), holm_cell(c), finding_cell(c),
                      effect_cell(c.reference_values, c.other_values));
}

// Each arm's endpoint and what it should be read with: a confound (species), a ceiling (best F),
// a transient the population mean pays for (falls).
void write_arm_table(std::ostringstream& md, const StudyAnalysis& a, const RunMeasure& m) {
  const std::size_t tail = tail_generations(a.plan.generations);
  md << fmt::format(
      "| arm | runs | primary endpoint: mean ± std | median | mean species, {} | best F, last generation | trials "
      "that fell, last generation (%) |\n|---|---|---|---|---|---|---|\n",
      tail == 1 ? std::string("last generation") : fmt::format("last {} generations", tail));
  for (const auto& arm : a.plan.methods) {
    const auto v = method_values(a, arm, m);
    const std::size_t n = v.size();
    const std::string mid = n == 0 ? "–" : fmt::format("{:.3f}", median(v));
    auto of = [&](double RunAnalysis::*field, double scale) {
      return method_values(a, arm, [&](const RunAnalysis& r) { return scale * (r.*field); });
    };
    md << fmt::format("| {} | {} | {} | {} | {} | {} | {} |\n", label(arm), n, mean_std(v), mid,
                      mean_std(of(&RunAnalysis::last20_species, 1), "{:.2f}"),
                      mean_std(of(&RunAnalysis::final_best, 1)),
                      mean_std(of(&RunAnalysis::final_fall_fraction, 100), "{:.1f}"));
  }
}

}  // namespace

std::string arm_comparisons_section(const StudyAnalysis& a, const std::vector<ArmComparison>& cs, const RunMeasure& m,
                                    const std::string& endpoint) {
  const auto& arms = a.plan.methods;
  std::ostringstream md;
  md << "\n## The arms compared\n\n";
  md << fmt::format(
      "This study has {} arms. Its primary analysis compares the first arm, {} (the reference), with each other "
      "arm on the primary endpoint, {}: two-sided Mann-Whitney U on one value per run, Holm over these {} "
      "comparisons. A comparison is a finding only when its Holm p is below 0.05. The other pairs of arms are "
      "secondary: reported with their own p, never a finding. Effects are reference − other, as in the claims "
      "table. \"Not a finding\" does not mean \"equal\": the shift intervals say which differences the data "
      "leave open.\n\n",
      arms.size(), label(arms.at(0)), endpoint, primary_tests(cs));
  write_comparisons_table(md, cs);
  std::vector<std::string> findings;
  for (const auto& c : cs)
    if (c.finding()) findings.push_back(direction(c));
  md << (findings.empty() ? std::string("\nFindings: none of the primary comparisons.\n\n")
                          : fmt::format("\nFindings: {}.\n\n", fmt::join(findings, "; ")));
  write_arm_table(md, a, m);
  return md.str();
}

void write_arm_comparisons_csv(const std::filesystem::path& file, const std::vector<ArmComparison>& cs) {
  std::ostringstream csv;
  csv << "reference,other,role,n_reference,n_other,mean_reference,mean_other,u,exact,p,holm_p,cliffs_delta,"
         "hl_shift,hl_low,hl_high,hl_coverage,boot_low,boot_high\n";
  for (const auto& c : cs) {
    csv << fmt::format("{},{},{},{},{}", c.reference, c.other, c.primary ? "primary" : "secondary",
                       c.reference_values.size(), c.other_values.size());
    if (c.reference_values.empty() || c.other_values.empty()) {
      csv << ",,,,,,,,,,,,,\n";
      continue;
    }
    const RankSumTest t = mann_whitney_u(c.reference_values, c.other_values);
    const ShiftEstimate hl = hodges_lehmann(c.reference_values, c.other_values);
    const Interval boot = bootstrap_mean_difference(c.reference_values, c.other_values);
    csv << fmt::format(
        ",{:.17g},{:.17g},{:.17g},{},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g}\n",
        summarize(c.reference_values).mean, summarize(c.other_values).mean, t.u, t.exact ? 1 : 0, c.p, c.holm,
        cliffs_delta(c.reference_values, c.other_values), hl.estimate, hl.low, hl.high, hl.coverage, boot.low,
        boot.high);
  }
  evolution::write_file_atomically(file, csv.str());
}

}  // namespace taugait::experiment
