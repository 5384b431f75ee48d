// Genome files and checkpoints: exact round trips, atomic writes, and every malformed case
// refused with a message that names it.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>

#include <taugait/config/fnv1a.hpp>
#include <taugait/evolution/errors.hpp>
#include <taugait/evolution/reproduction.hpp>
#include <taugait/evolution/serialization.hpp>

using namespace taugait::evolution;

namespace {

const std::string kConfigs = std::string(TAUGAIT_SOURCE_DIR) + "/configs/neat/";

Genome sample() {
  NeatConfig c;
  c.activations = {Activation::sine, Activation::gaussian};
  InnovationRecord r(9, 0);
  Rng rng(11);
  Genome g = initial_genome(5, 4, c, r, rng);
  mutate_add_node(g, c, r, rng);
  g.connections[0].weight = 1.0 / 3.0;
  g.connections[1].weight = -5e-324;  // denormal: must survive
  g.id = 5;
  return g;
}

std::string error_of(const std::string& text) {
  try {
    parse_genome(text, "g.yaml");
  } catch (const InvalidInput& e) {
    return e.what();
  }
  return "(no error)";
}

std::string checkpoint_error(const std::string& text) {
  try {
    parse_checkpoint(text, "c.yaml");
  } catch (const InvalidInput& e) {
    return e.what();
  }
  return "(no error)";
}

PopulationState small_state(NeatConfig& config) {
  config = load_neat_config(kConfigs + "paper.yaml");
  config.population_size = 6;
  Population p(config, 5, 4, 9);
  std::vector<double> f(6, 1.0);
  p.advance(f);
  return p.state();
}

}  // namespace

TEST(GenomeFile, RoundTripsExactly) {
  GenomeFile f{sample(), "tau-hyperneat", {{"fitness", 7.25}, {"generation", 3}}};
  const auto path = std::filesystem::path(::testing::TempDir()) / "champion.genome.yaml";
  save_genome(path, f);
  const GenomeFile back = load_genome(path);
  EXPECT_EQ(back.genome, f.genome);
  EXPECT_EQ(back.method, "tau-hyperneat");
  EXPECT_EQ(back.info, f.info);
}

TEST(GenomeFile, MalformedFilesAreNamed) {
  const std::string good = genome_to_yaml({sample(), "hyperneat", {}});
  EXPECT_EQ(error_of(good), "(no error)");
  auto replace = [&](const std::string& from, const std::string& to) {
    std::string s = good;
    const auto p = s.find(from);
    EXPECT_NE(p, std::string::npos) << from;
    return s.replace(p, from.size(), to);
  };
  EXPECT_NE(error_of(replace("activation: sine", "activation: relu")).find("unknown activation 'relu'"),
            std::string::npos);
  EXPECT_NE(error_of(replace("weight: 0.3333333333333333", "weight: .nan")).find("is not a number"), std::string::npos);
  EXPECT_NE(error_of(replace("target: 5", "target: 77")).find("dangling target 77"), std::string::npos);
  EXPECT_NE(error_of(replace("innovation: 1,", "innovation: 0,")).find("duplicate innovation 0"), std::string::npos);
  EXPECT_NE(error_of(replace("source: 0, target: 5", "source: 5, target: 0")).find("leads into input 0"),
            std::string::npos);
  EXPECT_NE(error_of(good.substr(0, good.size() / 2)).find("g.yaml"), std::string::npos);  // truncated
  EXPECT_NE(error_of("taugait_genome: 9\n").find("version 9 is not supported"), std::string::npos);
  EXPECT_NE(error_of("hello: 1\n").find("not a taugait genome file"), std::string::npos);
  EXPECT_THROW(load_genome("/nonexistent.yaml"), InvalidInput);
}

TEST(GenomeFile, TyposTruncationAndOversizeAreRefused) {
  const std::string good = genome_to_yaml({sample(), "hyperneat", {}});
  auto replace = [&](const std::string& from, const std::string& to) {
    std::string s = good;
    const auto p = s.find(from);
    EXPECT_NE(p, std::string::npos) << from;
    return s.replace(p, from.size(), to);
  };
  EXPECT_NE(error_of(replace("method:", "methdo:")).find("g.yaml: methdo: unknown key"), std::string::npos);
  EXPECT_NE(error_of(replace("method: hyperneat", "method: hyperneat\nmethod: tau-hyperneat")).find("appears twice"),
            std::string::npos);
  EXPECT_NE(error_of(replace("weight: 0.3333333333333333", "wieght: 0.3333333333333333"))
                .find("genome.connections[0].wieght: unknown key"),
            std::string::npos);
  // A saved file carries a checksum: cut at a line end it is still valid YAML, and refused.
  const auto path = std::filesystem::path(::testing::TempDir()) / "truncated.genome.yaml";
  save_genome(path, {sample(), "hyperneat", {}});
  std::string saved;
  {
    std::ifstream in(path);
    saved.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  EXPECT_EQ(saved.rfind("# checksum fnv1a64 ", 0), 0u);
  // The checksum is the standard FNV-1a of the rest; a file of an older build carries the legacy
  // basis' value without the word, and still reads.
  const std::string body = saved.substr(saved.find('\n') + 1);
  EXPECT_EQ(saved.substr(0, saved.find('\n')),
            fmt::format("# checksum fnv1a64 {:016x}", taugait::config::fnv1a64(body)));
  const std::string legacy =
      fmt::format("# checksum {:016x}\n", taugait::config::fnv1a64(body, taugait::config::kLegacyBasis)) + body;
  EXPECT_EQ(error_of(legacy), "(no error)");
  EXPECT_NE(error_of(fmt::format("# checksum {:016x}\n", taugait::config::fnv1a64(body)) + body)
                .find("checksum does not match"),
            std::string::npos);
  const std::string cut = saved.substr(0, saved.rfind("\n    - {", saved.size() - 2) + 1);
  EXPECT_NE(error_of(cut).find("checksum does not match"), std::string::npos) << cut;
  EXPECT_EQ(error_of(saved.substr(saved.find('\n') + 1)), "(no error)");  // without the line: as written by hand
  // More genes than the system carries: refused before building anything.
  Genome big = sample();
  for (std::uint32_t i = 0; i < kGenomeMaxNodes; ++i)
    big.nodes.push_back({1000 + i, NodeKind::hidden, Activation::sine});
  EXPECT_NE(error_of(genome_to_yaml({big, "", {}})).find("nodes; at most 256"), std::string::npos);
}

TEST(GenomeFile, CyclesAreRejected) {
  Genome g = sample();
  // Close a loop through the hidden node: output -> hidden.
  const auto hidden = g.nodes.back().id;
  g.connections.push_back({999, 5, hidden, 0.5, true});
  EXPECT_NE(error_of(genome_to_yaml({g, "", {}})).find("has a cycle"), std::string::npos);
}

TEST(Checkpoint, TheNeatConfigRoundTripsWithEveryFieldChanged) {
  // Every field off its default: a field the checkpoint forgets would come back as the default,
  // and a resumed run would not be the run it continues.
  NeatConfig c;
  c.population_size = 77;
  c.generations = 66;
  c.excess_coefficient = 1.1;
  c.disjoint_coefficient = 1.2;
  c.weight_coefficient = 0.3;
  c.distance_weights = DistanceWeights::sum;
  c.distance_small_genome = 11;
  c.distance_small_weight_adjust = true;
  c.distance_enabled_only = true;
  c.compatibility_threshold = 5.5;
  c.target_species = 9;
  c.threshold_step = 0.25;
  c.threshold_min = 0.5;
  c.selection = SelectionScheme::global_roulette;
  c.survival_threshold = 0.3;
  c.species_elitism = 2;
  c.elitism_min_species_size = 4;
  c.stagnation_generations = 12;
  c.mutation_only_fraction = 0.35;
  c.interspecies_mating = 0.002;
  c.crossover_rule = CrossoverRule::union_;
  c.crossover_weight_mutation = false;
  c.disabled_gene_inherit_disabled = 0.5;
  c.weight_mutation = WeightMutationMode::blend;
  c.weight_mutation_genome_rate = 0.7;
  c.weight_mutation_connection_rate = 0.6;
  c.perturb_power = 0.45;
  c.reset_rate = 0.15;
  c.blend_keep = 0.7;
  c.weight_limit = 3.0;
  c.init_range = 0.9;
  c.add_node_small = 0.011;
  c.add_node_large = 0.012;
  c.add_connection_small = 0.013;
  c.add_connection_large = 0.014;
  c.large_genome_connections = 12;
  c.max_nodes = 40;
  c.max_connections = 90;
  c.toggle_enable_rate = 0.01;
  c.activations = {Activation::sine, Activation::gaussian};
  c.activation_mutation_rate = 0.2;
  c.activation_scope = ActivationScope::hidden_and_outputs;
  c.input_activation = Activation::sigmoid;
  c.output_activation = Activation::identity;
  const NeatConfig back = parse_neat_config(neat_config_to_yaml(c), "round trip");
  EXPECT_TRUE(back == c) << neat_config_to_yaml(back) << "\nexpected\n" << neat_config_to_yaml(c);
  NeatConfig defaults;
  EXPECT_FALSE(defaults == c);
}

TEST(Checkpoint, TruncatedOrCorruptFilesAreRefused) {
  NeatConfig config;
  const auto st = small_state(config);
  const std::string text = checkpoint_to_yaml(config, st);
  EXPECT_EQ(checkpoint_error(text), "(no error)");
  EXPECT_NE(checkpoint_error(text.substr(0, text.size() * 2 / 3)).find("truncated"), std::string::npos);
  EXPECT_NE(checkpoint_error(text.substr(0, text.size() - 5)).find("truncated"), std::string::npos);
  std::string flipped = text;
  flipped[flipped.size() / 2] ^= 1;
  EXPECT_NE(checkpoint_error(flipped).find("checksum does not match"), std::string::npos);
}

TEST(Checkpoint, SemanticDefectsAreNamedEvenWithAValidChecksum) {
  NeatConfig config;
  auto expect = [&](PopulationState st, const std::string& what) {
    const std::string e = checkpoint_error(checkpoint_to_yaml(config, st));
    EXPECT_NE(e.find(what), std::string::npos) << e;
  };
  auto st = small_state(config);
  {
    auto bad = st;
    bad.genomes[1].connections[0].innovation = 12345;
    bad.genomes[1].connections[0].source = 1;  // 1 -> 5 already exists with another innovation
    expect(bad, "genomes[1]");
  }
  {
    auto bad = st;
    bad.genomes[2].connections[3].target = 99;
    expect(bad, "dangling target 99");
  }
  {
    auto bad = st;
    bad.genomes[2].id = bad.genomes[3].id;
    expect(bad, "duplicate genome id");
  }
  {
    auto bad = st;
    bad.species[0].members.push_back(424242);
    expect(bad, "genome 424242 is not in the population");
  }
  {
    auto bad = st;
    bad.genomes[0].connections[0].weight = INFINITY;
    expect(bad, "genomes[0].connections[0].weight");
  }
  {
    auto bad = st;
    bad.genomes[0].num_inputs = 4;
    expect(bad, "genomes[0]");
  }
}

TEST(Checkpoint, WritesAreAtomic) {
  NeatConfig config;
  const auto st = small_state(config);
  const auto dir = std::filesystem::path(::testing::TempDir()) / "atomic";
  std::filesystem::create_directories(dir);
  const auto path = dir / "checkpoint.yaml";
  write_checkpoint(path, config, st);
  write_checkpoint(path, config, st);  // replaces in one step
  std::size_t files = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir)) ++files;
  EXPECT_EQ(files, 1u);  // no temporary left behind
  EXPECT_EQ(read_checkpoint(path).state, st);
}

TEST(Checkpoint, RotationNeverDemotesAnUnreadableCheckpoint) {
  NeatConfig config;
  const auto st = small_state(config);
  const auto dir = std::filesystem::path(::testing::TempDir()) / "rotation";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  save_run_checkpoint(dir, config, st);
  save_run_checkpoint(dir, config, st);  // a verified current one becomes the previous one
  EXPECT_EQ(read_checkpoint(dir / kPreviousCheckpointFile).state, st);
  // checkpoint.yaml damaged (a crash, a bad disk): resume reads the previous one ...
  std::ofstream(dir / kCheckpointFile) << "generation: 3\n# truncated";
  EXPECT_EQ(load_run_checkpoint(dir).file, dir / kPreviousCheckpointFile);
  // ... and the next save must not rename the damaged file over the good previous one.
  Population p(config, st);
  p.advance(std::vector<double>(6, 2.0));
  save_run_checkpoint(dir, config, p.state());
  EXPECT_EQ(read_checkpoint(dir / kPreviousCheckpointFile).state, st);
  EXPECT_EQ(read_checkpoint(dir / kCheckpointFile).state, p.state());
  EXPECT_TRUE(std::filesystem::exists(dir / "checkpoint.unreadable.yaml"));  // kept for a look, never used
}

// The checkpoint writer emits exactly what yaml-cpp's emitter wrote: every committed checkpoint
// (written by it, in every study) parses and writes back to its own bytes. So does a population
// with empty sequences (no splits, no history yet), in the layout yaml-cpp gives them.
TEST(Checkpoint, EveryCommittedCheckpointWritesBackToItsOwnBytes) {
  std::size_t checked = 0, legacy = 0;
  for (const auto& e :
       std::filesystem::recursive_directory_iterator(std::string(TAUGAIT_SOURCE_DIR) + "/docs/results")) {
    const std::string name = e.path().filename().string();
    if (name != kCheckpointFile && name != kPreviousCheckpointFile) continue;
    std::ifstream in(e.path(), std::ios::binary);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const Checkpoint cp = parse_checkpoint(text, e.path().string());
    std::string again = checkpoint_to_yaml(cp.config, cp.state);
    // Files from before the standard FNV-1a carry a legacy checksum line: their bodies compare.
    if (text.find("\n# checksum fnv1a64 ") == std::string::npos) {
      again = again.substr(0, again.rfind("# checksum ")) + text.substr(text.rfind("# checksum "));
      ++legacy;
    }
    const auto at = std::mismatch(again.begin(), again.end(), text.begin(), text.end()).first - again.begin();
    ASSERT_EQ(again, text) << e.path() << " differs at byte " << at << ": written '" << again.substr(at, 60)
                           << "', committed '" << text.substr(at, 60) << "'";
    ++checked;
  }
  EXPECT_GE(checked, 100u);    // the studies under docs/results hold over a hundred
  EXPECT_LT(legacy, checked);  // and some of the current form, checksum line included
}

TEST(Checkpoint, EmptySequencesAreWrittenAsYamlCppWroteThem) {
  NeatConfig config = load_neat_config(kConfigs + "paper.yaml");
  config.population_size = 2;
  const Population p(config, 5, 4, 9);  // generation 0: no splits, no history
  const std::string text = checkpoint_to_yaml(config, p.state());
  EXPECT_NE(text.find("\n  splits: []\n"), std::string::npos);
  EXPECT_NE(text.find("\nhistory:\n  []\n# checksum fnv1a64 "), std::string::npos) << text;
  EXPECT_EQ(parse_checkpoint(text).state, p.state());
}
