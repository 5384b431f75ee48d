#include <taugait/evolution/distance.hpp>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <vector>

namespace taugait::evolution {

double compatibility_distance(const Genome& a, const Genome& b, const NeatConfig& config) {
  std::vector<ConnectionGene> enabled_a, enabled_b;
  if (config.distance_enabled_only) {
    std::copy_if(a.connections.begin(), a.connections.end(), std::back_inserter(enabled_a),
                 [](const ConnectionGene& c) { return c.enabled; });
    std::copy_if(b.connections.begin(), b.connections.end(), std::back_inserter(enabled_b),
                 [](const ConnectionGene& c) { return c.enabled; });
  }
  const auto& ca = config.distance_enabled_only ? enabled_a : a.connections;
  const auto& cb = config.distance_enabled_only ? enabled_b : b.connections;
  if (ca.empty() && cb.empty()) return 0;
  const std::uint64_t max_a = ca.empty() ? 0 : ca.back().innovation;
  const std::uint64_t max_b = cb.empty() ? 0 : cb.back().innovation;
  std::size_t i = 0, j = 0;
  double excess = 0, disjoint = 0, weight_diff = 0, matching = 0;
  while (i < ca.size() || j < cb.size()) {
    if (i < ca.size() && j < cb.size() && ca[i].innovation == cb[j].innovation) {
      weight_diff += std::fabs(ca[i].weight - cb[j].weight);
      ++matching;
      ++i;
      ++j;
    } else if (j >= cb.size() || (i < ca.size() && ca[i].innovation < cb[j].innovation)) {
      (ca[i].innovation > max_b ? excess : disjoint) += 1;
      ++i;
    } else {
      (cb[j].innovation > max_a ? excess : disjoint) += 1;
      ++j;
    }
  }
  const std::size_t larger = std::max(ca.size(), cb.size());
  const bool small = larger < config.distance_small_genome;
  const double n = small ? 1.0 : static_cast<double>(larger);
  double w = 0;
  if (matching > 0) w = config.distance_weights == DistanceWeights::mean ? weight_diff / matching : weight_diff;
  const double c3 = config.weight_coefficient;
  const double adjust = config.distance_small_weight_adjust && small && c3 > 0 && c3 < 1 ? 1.0 / c3 : 1.0;
  return config.excess_coefficient * excess / n + config.disjoint_coefficient * disjoint / n + c3 * w * adjust;
}

}  // namespace taugait::evolution
