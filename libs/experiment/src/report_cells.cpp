#include <taugait/experiment/report_cells.hpp>

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include <taugait/experiment/effect_size.hpp>
#include <taugait/experiment/rank_sum_test.hpp>

namespace taugait::experiment {

std::string label(const std::string& method) {
  if (method == "hyperneat") return "HyperNEAT";
  if (method == "tau-hyperneat") return "τ-HyperNEAT";
  if (method == "tau-zero") return "τ-zero";
  if (method == "tau-fixed") return "τ-fixed";
  if (method == "hyperneat-leaky") return "HyperNEAT-leaky";
  return method;
}
std::string short_label(const std::string& method) {
  if (method == "hyperneat") return "H";
  if (method == "tau-hyperneat") return "τ";
  if (method == "tau-zero") return "τ0";
  if (method == "tau-fixed") return "τf";
  if (method == "hyperneat-leaky") return "Hℓ";
  return method;
}

std::string mean_std(const std::vector<double>& v, const char* format) {
  if (v.empty()) return "–";
  const Summary s = summarize(v);
  return fmt::format(fmt::runtime(std::string(format) + " ± " + format), s.mean, s.stddev);
}

namespace {

// Every run of both methods has one value: a rank test and its effect sizes carry no information.
bool every_value_equal(const std::vector<double>& a, const std::vector<double>& b) {
  const auto [lo_a, hi_a] = std::minmax_element(a.begin(), a.end());
  const auto [lo_b, hi_b] = std::minmax_element(b.begin(), b.end());
  return std::min(*lo_a, *lo_b) == std::max(*hi_a, *hi_b);
}

}  // namespace

std::string test_cell(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.empty() || b.empty()) return "–";
  const RankSumTest t = mann_whitney_u(a, b);
  return fmt::format("U = {:.1f}, p = {:.3g} ({}; n = {}, {})", t.u, t.p_two_sided, t.exact ? "exact" : "normal", t.n1,
                     t.n2);
}

std::string effect_cell(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.empty() || b.empty()) return "–";
  if (every_value_equal(a, b)) return fmt::format("every run is at {:.3g}: no information", a.front());
  const RankSumTest t = mann_whitney_u(a, b);
  const ShiftEstimate hl = hodges_lehmann(a, b);
  const Interval boot = bootstrap_mean_difference(a, b);
  const auto runs = runs_for_power(t.effect);
  return fmt::format(
      "δ = {:+.2f}; shift {:+.3g} [{:+.3g}, {:+.3g}] ({:.1f} %); Δmean [{:+.3g}, {:+.3g}]; {}", cliffs_delta(a, b),
      hl.estimate, hl.low, hl.high, 100 * hl.coverage, boot.low, boot.high,
      runs ? fmt::format("{:.0f} runs/method for 80 % power", *runs) : std::string("no effect to power"));
}

double rank_test_p(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.empty() || b.empty()) return std::numeric_limits<double>::quiet_NaN();
  if (every_value_equal(a, b)) return std::numeric_limits<double>::quiet_NaN();
  return mann_whitney_u(a, b).p_two_sided;
}

std::string with_holm(const std::string& test, double adjusted) {
  return std::isnan(adjusted) ? test : fmt::format("{}; Holm p = {:.3g}", test, adjusted);
}

}  // namespace taugait::experiment
