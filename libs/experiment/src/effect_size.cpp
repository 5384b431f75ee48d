#include <taugait/experiment/effect_size.hpp>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <stdexcept>

namespace taugait::experiment {

namespace {
void check(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.empty() || b.empty()) throw std::invalid_argument("effect sizes need two non-empty samples");
}
double quantile(std::vector<double> v, double q) {  // linear interpolation (type 7)
  std::sort(v.begin(), v.end());
  const double h = (static_cast<double>(v.size()) - 1) * q;
  const auto lo = static_cast<std::size_t>(std::floor(h));
  const std::size_t hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (h - static_cast<double>(lo)) * (v[hi] - v[lo]);
}
// The standard normal quantile (Acklam's rational approximation, |error| < 1.2e-9).
double normal_quantile(double p) {
  static const double a[] = {-3.969683028665376e+01, 2.209460984245205e+02,  -2.759285104469687e+02,
                             1.383577518672690e+02,  -3.066479806614716e+01, 2.506628277459239e+00};
  static const double b[] = {-5.447609879822406e+01, 1.615858368580409e+02, -1.556989798598866e+02,
                             6.680131188771972e+01, -1.328068155288572e+01};
  static const double c[] = {-7.784894002430293e-03, -3.223964580411365e-01, -2.400758277161838e+00,
                             -2.549732539343734e+00, 4.374664141464968e+00,  2.938163982698783e+00};
  static const double d[] = {7.784695709041462e-03, 3.224671290700398e-01, 2.445134137142996e+00,
                             3.754408661907416e+00};
  if (p < 0.02425) {
    const double q = std::sqrt(-2 * std::log(p));
    return (((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
           ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1);
  }
  if (p > 1 - 0.02425) return -normal_quantile(1 - p);
  const double q = p - 0.5, r = q * q;
  return (((((a[0] * r + a[1]) * r + a[2]) * r + a[3]) * r + a[4]) * r + a[5]) * q /
         (((((b[0] * r + b[1]) * r + b[2]) * r + b[3]) * r + b[4]) * r + 1);
}
}  // namespace

double cliffs_delta(const std::vector<double>& a, const std::vector<double>& b) {
  check(a, b);
  double more = 0, less = 0;
  for (double x : a)
    for (double y : b) {
      more += x > y;
      less += x < y;
    }
  return (more - less) / (static_cast<double>(a.size()) * static_cast<double>(b.size()));
}

std::vector<double> mann_whitney_null_counts(std::size_t n1, std::size_t n2) {
  // f[i][j][u]: arrangements of i a's and j b's with U = u; f(i, j) = f(i - 1, j) shifted by j + f(i, j - 1).
  std::vector<std::vector<std::vector<double>>> f(n1 + 1, std::vector<std::vector<double>>(n2 + 1));
  for (std::size_t i = 0; i <= n1; ++i) {
    for (std::size_t j = 0; j <= n2; ++j) {
      f[i][j].assign(i * j + 1, 0.0);
      if (i == 0 || j == 0) {
        f[i][j][0] = 1;
        continue;
      }
      for (std::size_t u = 0; u < f[i - 1][j].size(); ++u) f[i][j][u + j] += f[i - 1][j][u];
      for (std::size_t u = 0; u < f[i][j - 1].size(); ++u) f[i][j][u] += f[i][j - 1][u];
    }
  }
  return f[n1][n2];
}

ShiftEstimate hodges_lehmann(const std::vector<double>& a, const std::vector<double>& b, double level) {
  check(a, b);
  std::vector<double> d;
  for (double x : a)
    for (double y : b) d.push_back(x - y);
  std::sort(d.begin(), d.end());
  ShiftEstimate s;
  const std::size_t m = d.size();
  s.estimate = m % 2 ? d[m / 2] : (d[m / 2 - 1] + d[m / 2]) / 2;
  // k: the largest count with P(U <= k - 1) <= (1 - level) / 2; the interval is [d_(k), d_(m + 1 - k)].
  const std::vector<double> counts = mann_whitney_null_counts(a.size(), b.size());
  const double total = std::accumulate(counts.begin(), counts.end(), 0.0);
  const double tail = (1 - level) / 2;
  std::size_t k = 0;  // P(U <= k - 1), summed as k grows
  double below = 0;
  while (k < counts.size() && below + counts[k] / total <= tail) below += counts[k++] / total;
  if (k == 0) {  // no interval short of every difference reaches the level
    s.low = d.front();
    s.high = d.back();
    s.coverage = 1;
    return s;
  }
  s.low = d[k - 1];
  s.high = d[m - k];
  s.coverage = 1 - 2 * below;
  return s;
}

Interval bootstrap_mean_difference(const std::vector<double>& a, const std::vector<double>& b, double level,
                                   std::size_t resamples, std::uint64_t seed) {
  check(a, b);
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<std::size_t> pa(0, a.size() - 1), pb(0, b.size() - 1);
  std::vector<double> diffs(resamples);
  for (auto& d : diffs) {
    double sa = 0, sb = 0;
    for (std::size_t i = 0; i < a.size(); ++i) sa += a[pa(rng)];
    for (std::size_t i = 0; i < b.size(); ++i) sb += b[pb(rng)];
    d = sa / static_cast<double>(a.size()) - sb / static_cast<double>(b.size());
  }
  return {quantile(diffs, (1 - level) / 2), quantile(diffs, 1 - (1 - level) / 2)};
}

std::optional<double> runs_for_power(double p_greater, double alpha, double power) {
  const double e = p_greater - 0.5;
  if (std::fabs(e) < 1e-12) return std::nullopt;
  const double z = normal_quantile(1 - alpha / 2) + normal_quantile(power);
  // Noether (1987), equal groups: N = z^2 / (3 (p - 1/2)^2) in total, half of it per group.
  return std::ceil(z * z / (6 * e * e));
}

}  // namespace taugait::experiment
