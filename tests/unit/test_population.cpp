// The population: same seed, same run; a resumed run equals the uninterrupted one; NEAT with
// configs/neat/standard.yaml solves XOR; bad fitness and bad checkpoints are refused by name.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include <taugait/evolution/cppn.hpp>
#include <taugait/evolution/errors.hpp>
#include <taugait/evolution/population.hpp>
#include <taugait/evolution/serialization.hpp>

using namespace taugait::evolution;

namespace {

const std::string kConfigs = std::string(TAUGAIT_SOURCE_DIR) + "/configs/neat/";

// XOR with a bias input; outputs mapped from [-1, 1] to [0, 1].
struct Xor {
  static constexpr double cases[4][3] = {{0, 0, 0}, {0, 1, 1}, {1, 0, 1}, {1, 1, 0}};
  static std::array<double, 4> outputs(const Genome& g) {
    Cppn net(g);
    std::array<double, 4> y{};
    for (int i = 0; i < 4; ++i) {
      const double in[3] = {cases[i][0], cases[i][1], 1.0};
      double out[1];
      net.evaluate(in, out);
      y[i] = 0.5 * (out[0] + 1.0);
    }
    return y;
  }
  static double fitness(const Genome& g) {
    const auto y = outputs(g);
    double err = 0;
    for (int i = 0; i < 4; ++i) err += std::fabs(y[i] - cases[i][2]);
    return (4.0 - err) * (4.0 - err);
  }
  static bool solved(const Genome& g, double margin = 0.1) {
    const auto y = outputs(g);
    for (int i = 0; i < 4; ++i) {
      if (cases[i][2] > 0.5 ? y[i] < 0.5 + margin : y[i] > 0.5 - margin) return false;
    }
    return true;
  }
};

std::vector<double> score(const Population& p) {
  std::vector<double> f;
  for (const auto& g : p.genomes()) f.push_back(Xor::fitness(g));
  return f;
}

NeatConfig paper_config() {
  return load_neat_config(kConfigs + "paper.yaml");
}

// A cheap stand-in for a gait trial: a pure function of the genome (the CPPN's response on a
// few points), so runs can be compared exactly.
std::vector<double> score_like_gait(const Population& p) {
  std::vector<double> f;
  for (const auto& g : p.genomes()) {
    Cppn net(g);
    double sum = 0;
    std::vector<double> out(g.num_outputs);
    for (int i = 0; i < 4; ++i) {
      const double in[5] = {0.35 * i - 0.5, 0.1, -0.2, 0.3 * i, 0.5};
      net.evaluate(std::span<const double>(in, g.num_inputs), out);
      for (double o : out) sum += o * (i % 2 ? 1 : -1);
    }
    f.push_back(10.0 / (1.0 + std::exp(-sum)));
  }
  return f;
}

}  // namespace

TEST(Population, XorIsSolvedWithStandardConfig) {
  const NeatConfig c = load_neat_config(kConfigs + "standard.yaml");
  int solved = 0;
  std::vector<std::string> report;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    Population p(c, 3, 1, seed);
    bool done = false;
    std::uint32_t gen = 0;
    for (; gen < 150 && !done; ++gen) {
      const auto f = score(p);
      for (std::size_t i = 0; i < f.size() && !done; ++i) done = Xor::solved(p.genomes()[i]);
      if (!done) p.advance(f);
    }
    solved += done;
    report.push_back("seed " + std::to_string(seed) +
                     (done ? " solved at generation " + std::to_string(gen - 1) : " not solved"));
  }
  std::string all;
  for (const auto& r : report) all += r + "\n";
  EXPECT_GE(solved, 9) << all;
  std::cout << all;
}

TEST(Population, SameSeedSameRun) {
  const NeatConfig c = paper_config();
  Population a(c, 5, 4, 42), b(c, 5, 4, 42);
  for (int g = 0; g < 6; ++g) {
    a.advance(score_like_gait(a));
    b.advance(score_like_gait(b));
  }
  EXPECT_EQ(a.state(), b.state());
  Population other(c, 5, 4, 43);
  EXPECT_NE(a.state().genomes, other.state().genomes);
}

TEST(Population, ResumeFromCheckpointEqualsUninterrupted) {
  for (const char* file : {"paper.yaml", "paper-code.yaml", "standard.yaml"}) {
    const NeatConfig c = load_neat_config(kConfigs + file);
    Population straight(c, 5, 4, 7);
    for (int g = 0; g < 8; ++g) straight.advance(score_like_gait(straight));

    Population first(c, 5, 4, 7);
    for (int g = 0; g < 4; ++g) first.advance(score_like_gait(first));
    const auto path = std::filesystem::path(::testing::TempDir()) / "resume.checkpoint.yaml";
    write_checkpoint(path, first.config(), first.state());
    const Checkpoint cp = read_checkpoint(path);
    EXPECT_EQ(cp.state, first.state()) << file;  // exact, RNG state and doubles included
    Population resumed(cp.config, cp.state);
    for (int g = 0; g < 4; ++g) resumed.advance(score_like_gait(resumed));
    EXPECT_EQ(resumed.state(), straight.state()) << file;
    EXPECT_EQ(resumed.history(), straight.history()) << file;
  }
}

TEST(Population, BadFitnessIsRefusedAndNothingChanges) {
  Population p(paper_config(), 5, 4, 1);
  const auto before = p.state();
  std::vector<double> f(p.genomes().size(), 1.0);
  f[3] = std::nan("");
  EXPECT_THROW(p.advance(f), InvalidInput);
  f[3] = -1;
  EXPECT_THROW(p.advance(f), InvalidInput);
  f.pop_back();
  EXPECT_THROW(p.advance(f), InvalidInput);
  EXPECT_EQ(p.state(), before);
}

TEST(Population, ChampionAndHistoryAreKept) {
  Population p(paper_config(), 5, 4, 3);
  double best = 0;
  for (int g = 0; g < 5; ++g) {
    const auto f = score_like_gait(p);
    best = std::max(best, *std::max_element(f.begin(), f.end()));
    const auto& st = p.advance(f);
    EXPECT_EQ(st.generation, static_cast<std::uint32_t>(g));
    EXPECT_GT(st.species, 0u);
  }
  ASSERT_TRUE(p.champion().has_value());
  EXPECT_EQ(p.champion()->fitness, best);
  EXPECT_EQ(p.history().size(), 5u);
  EXPECT_EQ(p.genomes().size(), 100u);
}

TEST(Population, RandomSearchDrawsEveryGenerationFromTheInitialPriorAndKeepsTheBest) {
  NeatConfig c = paper_config();
  c.selection = SelectionScheme::random_search;
  Population p(c, 5, 4, 11), again(c, 5, 4, 11);
  const Genome first = p.genomes().front();
  double best = 0;
  for (int g = 0; g < 3; ++g) {
    const auto f = score_like_gait(p);
    best = std::max(best, *std::max_element(f.begin(), f.end()));
    p.advance(f);
    again.advance(score_like_gait(again));
  }
  // Every genome is an initial one, fresh: the minimal topology (inputs x outputs, no hidden node,
  // every link enabled), new weights, new ids.
  ASSERT_EQ(p.genomes().size(), c.population_size);
  for (const auto& g : p.genomes()) {
    EXPECT_EQ(g.nodes.size(), 9u);
    EXPECT_EQ(g.connections.size(), 20u);
    for (const auto& link : g.connections) EXPECT_TRUE(link.enabled);
    EXPECT_GE(g.id, 3u * c.population_size);
  }
  EXPECT_NE(p.genomes().front().connections.front().weight, first.connections.front().weight);
  EXPECT_EQ(p.champion()->fitness, best);  // the best of every draw is kept
  EXPECT_EQ(p.state(), again.state());     // seeded: the same draws
  // The scheme survives a checkpoint.
  const auto path = std::filesystem::path(::testing::TempDir()) / "random.checkpoint.yaml";
  write_checkpoint(path, p.config(), p.state());
  EXPECT_EQ(read_checkpoint(path).config.selection, SelectionScheme::random_search);
}
