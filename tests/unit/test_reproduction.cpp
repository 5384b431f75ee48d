// The variation operators keep every genome valid, and each does what NEAT says it does.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include <taugait/evolution/errors.hpp>
#include <taugait/evolution/neat_config.hpp>
#include <taugait/evolution/reproduction.hpp>

using namespace taugait::evolution;

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

namespace {
NeatConfig cppn_config() {
  NeatConfig c;
  c.activations = {Activation::sigmoid, Activation::gaussian, Activation::sine, Activation::cosine,
                   Activation::identity};
  c.activation_mutation_rate = 0.1;
  c.activation_scope = ActivationScope::all;
  c.add_node_small = c.add_node_large = 0.3;
  c.add_connection_small = c.add_connection_large = 0.5;
  c.toggle_enable_rate = 0.1;
  return c;
}
}  // namespace

TEST(Reproduction, InitialGenomeIsFullyConnected) {
  NeatConfig c;
  InnovationRecord r(9, 0);
  Rng rng(1);
  const Genome g = initial_genome(5, 4, c, r, rng);
  EXPECT_EQ(g.nodes.size(), 9u);
  EXPECT_EQ(g.connections.size(), 20u);
  EXPECT_NO_THROW(validate(g, 5u, 4u));
  for (const auto& cg : g.connections) {
    EXPECT_LE(std::fabs(cg.weight), c.init_range);
    EXPECT_EQ(*r.find_connection(cg.source, cg.target), cg.innovation);
  }
}

TEST(Reproduction, AddNodeSplitsALink) {
  NeatConfig c;
  InnovationRecord r(3, 0);
  Rng rng(2);
  Genome g = initial_genome(2, 1, c, r, rng);
  const Genome before = g;
  ASSERT_TRUE(mutate_add_node(g, c, r, rng));
  ASSERT_EQ(g.nodes.size(), 4u);
  const NodeGene& hidden = g.nodes.back();
  EXPECT_EQ(hidden.kind, NodeKind::hidden);
  int disabled = 0;
  for (const auto& old : before.connections) {
    const auto* now = g.connection(old.source, old.target);
    if (!now->enabled) {
      ++disabled;
      EXPECT_EQ(g.connection(old.source, hidden.id)->weight, 1.0);
      EXPECT_EQ(g.connection(hidden.id, old.target)->weight, old.weight);
      EXPECT_EQ(*r.find_split(old.source, old.target), hidden.id);
    }
  }
  EXPECT_EQ(disabled, 1);
  EXPECT_NO_THROW(validate(g));
}

TEST(Reproduction, ThousandsOfRandomOperationsKeepGenomesValid) {
  const NeatConfig c = cppn_config();
  InnovationRecord r(9, 0);
  Rng rng(3);
  std::vector<Genome> pool;
  for (int i = 0; i < 20; ++i) pool.push_back(initial_genome(5, 4, c, r, rng));
  for (int step = 0; step < 3000; ++step) {
    Genome& a = pool[below(rng, pool.size())];
    if (chance(rng, 0.3)) {
      const Genome& b = pool[below(rng, pool.size())];
      NeatConfig cc = c;
      cc.crossover_rule = chance(rng, 0.5) ? CrossoverRule::union_ : CrossoverRule::fitter;
      Genome child = crossover(a, b, step, cc, rng);
      ASSERT_NO_THROW(validate(child, 5u, 4u)) << "crossover at step " << step;
      pool[below(rng, pool.size())] = std::move(child);
    } else {
      mutate_child(a, true, c, r, rng);
      ASSERT_NO_THROW(validate(a, 5u, 4u)) << "mutation at step " << step;
    }
  }
  // Innovation numbers agree with the record across the whole pool.
  for (const auto& g : pool) {
    for (const auto& cg : g.connections) EXPECT_EQ(*r.find_connection(cg.source, cg.target), cg.innovation);
  }
}

TEST(Reproduction, AddConnectionNeverClosesALoop) {
  NeatConfig c = cppn_config();
  InnovationRecord r(3, 0);
  Rng rng(4);
  Genome g = initial_genome(2, 1, c, r, rng);
  for (int i = 0; i < 6; ++i) mutate_add_node(g, c, r, rng);
  int added = 0;
  while (mutate_add_connection(g, c, r, rng)) {
    ASSERT_NO_THROW(validate(g));
    ++added;
    ASSERT_LT(added, 1000);
  }
  // Saturated: every remaining pair would close a loop, link an output onward or duplicate.
  EXPECT_GT(added, 0);
}

TEST(Reproduction, FitterRuleTakesDisjointGenesFromTheFitterOnly) {
  NeatConfig c;
  InnovationRecord r(3, 0);
  Rng rng(5);
  Genome a = initial_genome(2, 1, c, r, rng);
  Genome b = a;
  mutate_add_node(a, c, r, rng);  // a: 2 extra genes
  mutate_add_node(b, c, r, rng);  // b: maybe another split
  const Genome child = crossover(a, b, 77, c, rng);
  EXPECT_EQ(child.id, 77u);
  std::set<std::uint64_t> fitter;
  for (const auto& g : a.connections) fitter.insert(g.innovation);
  for (const auto& g : child.connections) EXPECT_TRUE(fitter.count(g.innovation)) << g.innovation;
  EXPECT_EQ(child.connections.size(), a.connections.size());
  NeatConfig u = c;
  u.crossover_rule = CrossoverRule::union_;
  const Genome both = crossover(a, b, 78, u, rng);
  std::set<std::uint64_t> all = fitter;
  for (const auto& g : b.connections) all.insert(g.innovation);
  EXPECT_EQ(both.connections.size(), all.size());
}

TEST(Reproduction, BlendMutationIsTheReferenceFormula) {
  NeatConfig c;
  c.weight_mutation = WeightMutationMode::blend;
  c.weight_mutation_connection_rate = 1.0;
  c.blend_keep = 0.8;
  Genome g;
  g.num_inputs = 1;
  g.num_outputs = 1;
  g.nodes = {{0, NodeKind::input, Activation::identity}, {1, NodeKind::output, Activation::sigmoid}};
  g.connections = {{0, 0, 1, 0.5, true}};
  Rng rng(6), copy(6);
  mutate_weights(g, c, rng);
  uniform01(copy);  // the per-connection rate draw
  const double u = uniform(copy, -1.0, 1.0);
  EXPECT_DOUBLE_EQ(g.connections[0].weight, 0.8 * 0.5 + 0.2 * u);
}

TEST(Reproduction, GrowthStopsAtTheSizeCap) {
  // Every child splits a link and adds one; union crossover adds the other parent's genes. No
  // genome ever exceeds the cap, and genomes do reach it: the connection cap in the first
  // setting, the node cap in the second.
  auto grow = [](std::uint32_t max_nodes, std::uint32_t max_connections) {
    NeatConfig c = cppn_config();
    c.add_node_small = c.add_node_large = 1.0;
    c.add_connection_small = c.add_connection_large = 1.0;
    c.crossover_rule = CrossoverRule::union_;
    c.max_nodes = max_nodes;
    c.max_connections = max_connections;
    InnovationRecord r(9, 0);
    Rng rng(4);
    std::vector<Genome> pool;
    for (int i = 0; i < 10; ++i) pool.push_back(initial_genome(5, 4, c, r, rng));
    std::pair<std::size_t, std::size_t> largest{0, 0};
    for (int step = 0; step < 2000; ++step) {
      Genome& a = pool[below(rng, pool.size())];
      if (chance(rng, 0.3)) {
        Genome child = crossover(a, pool[below(rng, pool.size())], step, c, rng);
        pool[below(rng, pool.size())] = std::move(child);
      } else {
        mutate_child(a, true, c, r, rng);
      }
      for (const auto& g : pool) {
        EXPECT_LE(g.nodes.size(), max_nodes) << "step " << step;
        EXPECT_LE(g.connections.size(), max_connections) << "step " << step;
        largest.first = std::max(largest.first, g.nodes.size());
        largest.second = std::max(largest.second, g.connections.size());
      }
    }
    return largest;
  };
  EXPECT_GE(grow(30, 60).second + 2, 60u);  // add-node needs room for one node and two links
  EXPECT_EQ(grow(20, 2048).first, 20u);
}

TEST(Reproduction, TheSizeCapIsAConfigKeyBoundedByTheWire) {
  EXPECT_EQ(parse_neat_config("max_nodes: 40\nmax_connections: 90\n").max_connections, 90u);
  EXPECT_EQ(parse_neat_config("population_size: 10\n").max_nodes, kGenomeMaxNodes);
  EXPECT_THAT([&] { parse_neat_config("max_nodes: 257\n", "n.yaml"); },
              ThrowsMessage<InvalidInput>(HasSubstr("key 'max_nodes': value 257 is outside [1, 256]")));
}
