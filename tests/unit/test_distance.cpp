#include <gtest/gtest.h>

#include <taugait/evolution/distance.hpp>

using namespace taugait::evolution;

namespace {
Genome with_genes(std::vector<std::pair<std::uint64_t, double>> genes) {
  Genome g;
  g.num_inputs = 1;
  g.num_outputs = 1;
  g.nodes = {{0, NodeKind::input, Activation::identity}, {1, NodeKind::output, Activation::sigmoid}};
  std::uint32_t src = 100;
  for (auto [innov, w] : genes) {
    g.nodes.push_back({src, NodeKind::hidden, Activation::sigmoid});
    g.connections.push_back({innov, src++, 1, w, true});
  }
  return g;
}
}  // namespace

TEST(Distance, HandComputedExcessDisjointAndWeights) {
  // a: 1 2 3 4 5 ; b: 1 2 4 7 9  -> matching 1 2 4, disjoint 3 5 (a) 7 (b)... excess 9? no:
  // max(a) = 5, so b's 7 and 9 are excess; a's 3 and 5 are disjoint (both below max(b) = 9).
  const auto a = with_genes({{1, 0.5}, {2, -1.0}, {3, 0.0}, {4, 2.0}, {5, 0.0}});
  const auto b = with_genes({{1, 0.0}, {2, 1.0}, {4, 2.5}, {7, 0.0}, {9, 0.0}});
  NeatConfig c;
  c.excess_coefficient = 1.0;
  c.disjoint_coefficient = 2.0;
  c.weight_coefficient = 0.4;
  c.distance_small_genome = 20;  // N = 1
  // W = (0.5 + 2.0 + 0.5) / 3 = 1.0 ; delta = 1*2 + 2*2 + 0.4*1 = 6.4
  EXPECT_DOUBLE_EQ(compatibility_distance(a, b, c), 6.4);
  EXPECT_DOUBLE_EQ(compatibility_distance(b, a, c), 6.4);  // symmetric
  c.distance_weights = DistanceWeights::sum;               // W = 3.0
  EXPECT_DOUBLE_EQ(compatibility_distance(a, b, c), 2 + 4 + 1.2);
  c.distance_weights = DistanceWeights::mean;
  c.distance_small_genome = 3;  // both have 5 genes -> N = 5
  EXPECT_DOUBLE_EQ(compatibility_distance(a, b, c), 2.0 / 5 + 4.0 / 5 + 0.4);
  EXPECT_DOUBLE_EQ(compatibility_distance(a, a, c), 0.0);
}
