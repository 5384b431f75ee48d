#include <taugait/experiment/multiple_comparisons.hpp>

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

namespace taugait::experiment {

std::vector<double> holm_adjusted(const std::vector<double>& p) {
  for (std::size_t i = 0; i < p.size(); ++i)
    if (!(p[i] >= 0 && p[i] <= 1))
      throw std::invalid_argument(fmt::format("holm_adjusted: p[{}] = {} is not a probability", i, p[i]));
  std::vector<std::size_t> order(p.size());
  std::iota(order.begin(), order.end(), 0);
  // Stable, so equal p keep their order (the result does not depend on it either way).
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return p[a] < p[b]; });
  std::vector<double> adjusted(p.size());
  double running = 0;  // the step-down max keeps the adjusted values in the order of the raw ones
  const auto m = static_cast<double>(p.size());
  for (std::size_t k = 0; k < order.size(); ++k) {
    running = std::max(running, std::min(1.0, (m - static_cast<double>(k)) * p[order[k]]));
    adjusted[order[k]] = running;
  }
  return adjusted;
}

std::vector<double> holm_adjusted_secondary(const std::vector<double>& p, const std::vector<bool>& primary) {
  if (p.size() != primary.size())
    throw std::invalid_argument(
        fmt::format("holm_adjusted_secondary: {} p-values but {} primary flags", p.size(), primary.size()));
  std::vector<double> family;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (!primary[i] && !std::isnan(p[i])) family.push_back(p[i]);
  const std::vector<double> adjusted = holm_adjusted(family);
  std::vector<double> out(p.size(), std::numeric_limits<double>::quiet_NaN());
  for (std::size_t i = 0, k = 0; i < p.size(); ++i)
    if (!primary[i] && !std::isnan(p[i])) out[i] = adjusted[k++];
  return out;
}

}  // namespace taugait::experiment
