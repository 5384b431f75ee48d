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

TEST(Distance, ThePaperCodesSmallGenomeAdjustmentAndEnabledGenesOnly) {
  // The paper's code: below distance_small_genome genes the weight term is divided by c3 (< 1);
  // excess, disjoint and weights count enabled genes only.
  const auto a = with_genes({{1, 0.5}, {2, -1.0}, {3, 0.0}, {4, 2.0}, {5, 0.0}});
  auto b = with_genes({{1, 0.0}, {2, 1.0}, {4, 2.5}, {7, 0.0}, {9, 0.0}});
  NeatConfig c;
  c.weight_coefficient = 0.4;
  c.distance_weights = DistanceWeights::sum;
  c.distance_small_genome = 11;  // 5 genes: small
  c.distance_small_weight_adjust = true;
  // E = 2, D = 2, W = 3.0 summed, times 0.4 / 0.4 = 1: delta = 2 + 2 + 3 = 7
  EXPECT_DOUBLE_EQ(compatibility_distance(a, b, c), 7.0);
  c.distance_small_genome = 5;  // 5 genes: not small, N = 5, no adjustment
  EXPECT_DOUBLE_EQ(compatibility_distance(a, b, c), 2.0 / 5 + 2.0 / 5 + 0.4 * 3.0);
  c.distance_small_genome = 11;
  c.weight_coefficient = 1.5;  // c3 >= 1: no adjustment (the code's condition)
  EXPECT_DOUBLE_EQ(compatibility_distance(a, b, c), 2 + 2 + 1.5 * 3.0);
  c.weight_coefficient = 0.4;
  // b's gene 2 disabled: with enabled-only it is absent from b, so a's 2 is disjoint; W = 0.5 + 0.5.
  b.connections[1].enabled = false;
  c.distance_enabled_only = true;
  EXPECT_DOUBLE_EQ(compatibility_distance(a, b, c), 2 + 3 + 1.0);
  c.distance_enabled_only = false;
  EXPECT_DOUBLE_EQ(compatibility_distance(a, b, c), 7.0);
}

TEST(Distance, TwoInitialCppnsOfEachMethod) {
  // Why it matters here: HyperNEAT's initial CPPN has 5 x 2 = 10 genes (small), tau-HyperNEAT's
  // 5 x 4 = 20 (not). Same weight differences |dw| = 0.5 per gene: without the adjustment
  // HyperNEAT's delta is 0.4 * 5 = 2, tau's 0.4 * 10 = 4; with it HyperNEAT's is 5.
  std::vector<std::pair<std::uint64_t, double>> ga, gb;
  for (std::uint64_t i = 0; i < 20; ++i) {
    ga.emplace_back(i, 0.0);
    gb.emplace_back(i, 0.5);
  }
  const auto tau_a = with_genes(ga), tau_b = with_genes(gb);
  const auto hyper_a = with_genes({ga.begin(), ga.begin() + 10}), hyper_b = with_genes({gb.begin(), gb.begin() + 10});
  NeatConfig c;
  c.weight_coefficient = 0.4;
  c.distance_weights = DistanceWeights::sum;
  c.distance_small_genome = 11;
  EXPECT_DOUBLE_EQ(compatibility_distance(hyper_a, hyper_b, c), 2.0);
  EXPECT_DOUBLE_EQ(compatibility_distance(tau_a, tau_b, c), 4.0);
  c.distance_small_weight_adjust = true;
  EXPECT_DOUBLE_EQ(compatibility_distance(hyper_a, hyper_b, c), 5.0);
  EXPECT_DOUBLE_EQ(compatibility_distance(tau_a, tau_b, c), 4.0);
}
