#pragma once

#include <taugait/evolution/genome.hpp>
#include <taugait/evolution/neat_config.hpp>

namespace taugait::evolution {

// NEAT's compatibility distance delta = c1*E/N + c2*D/N + c3*W over connection genes aligned by
// innovation: E excess, D disjoint, W the mean (or, as configured, sum) of |weight difference| of
// matching genes, N the larger genome's gene count (1 when both are below
// config.distance_small_genome).
double compatibility_distance(const Genome& a, const Genome& b, const NeatConfig& config);

}  // namespace taugait::evolution
