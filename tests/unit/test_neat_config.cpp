#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>

#include <taugait/evolution/errors.hpp>
#include <taugait/evolution/neat_config.hpp>

using namespace taugait::evolution;

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

namespace {
std::string error_of(const std::string& yaml) {
  try {
    parse_neat_config(yaml, "test.yaml");
  } catch (const InvalidInput& e) {
    return e.what();
  }
  return "(no error)";
}
const std::string kConfigs = std::string(TAUGAIT_SOURCE_DIR) + "/configs/neat/";
}  // namespace

TEST(NeatConfig, PaperYamlIsTable1) {
  const NeatConfig c = load_neat_config(kConfigs + "paper.yaml");
  EXPECT_EQ(c.population_size, 100u);
  EXPECT_EQ(c.generations, 100u);
  EXPECT_DOUBLE_EQ(c.mutation_only_fraction, 0.25);
  EXPECT_DOUBLE_EQ(c.interspecies_mating, 0.001);
  EXPECT_DOUBLE_EQ(c.add_node_small, 0.0008);
  EXPECT_DOUBLE_EQ(c.add_node_large, 0.0006);
  EXPECT_DOUBLE_EQ(c.add_connection_small, 0.0008);
  EXPECT_DOUBLE_EQ(c.add_connection_large, 0.0006);
  EXPECT_EQ(c.large_genome_connections, 10u);
  EXPECT_DOUBLE_EQ(c.weight_mutation_connection_rate, 0.3);
  EXPECT_DOUBLE_EQ(c.activation_mutation_rate, 0.1);
}

TEST(NeatConfig, PaperCodeAndStandardLoad) {
  const NeatConfig code = load_neat_config(kConfigs + "paper-code.yaml");
  EXPECT_EQ(code.selection, SelectionScheme::global_roulette);
  EXPECT_EQ(code.crossover_rule, CrossoverRule::union_);
  EXPECT_EQ(code.weight_mutation, WeightMutationMode::blend);
  EXPECT_DOUBLE_EQ(code.add_connection_small, 0.0009);
  const NeatConfig std_cfg = load_neat_config(kConfigs + "standard.yaml");
  EXPECT_EQ(std_cfg.population_size, 150u);
}

TEST(NeatConfig, ErrorsNameTheKey) {
  EXPECT_NE(error_of("populaton_size: 10").find("key 'populaton_size': unknown setting"), std::string::npos);
  EXPECT_NE(error_of("interspecies_mating: 1.5").find("key 'interspecies_mating': value 1.5 is outside [0, 1]"),
            std::string::npos);
  EXPECT_NE(error_of("population_size: 10.5").find("key 'population_size': expected a whole number"),
            std::string::npos);
  EXPECT_NE(error_of("selection: tournament").find("key 'selection': 'tournament' is not one of"), std::string::npos);
  EXPECT_NE(error_of("activations: [sigmoid, relu]").find("key 'activations': 'relu' is not one of abs, cosine"),
            std::string::npos);
  EXPECT_NE(error_of("add_node_small: lots").find("expected a number, got 'lots'"), std::string::npos);
  EXPECT_NE(error_of("[1, 2]").find("expected a mapping"), std::string::npos);
  EXPECT_NE(error_of("generations: 0").find("key 'generations': value 0 is outside [1, 1000000]"), std::string::npos);
  EXPECT_NE(error_of("a: [").find("not valid YAML"), std::string::npos);
  EXPECT_THROW(load_neat_config("/nonexistent.yaml"), InvalidInput);
}

TEST(NeatConfig, ARepeatedKeyOrAnEmptyFileIsAnError) {
  // yaml-cpp keeps both and a lookup sees the first: silently half-applied, so refused.
  EXPECT_NE(error_of("population_size: 10\ngenerations: 5\npopulation_size: 20\n")
                .find("test.yaml: key 'population_size': appears twice"),
            std::string::npos);
  // An empty (or comments-only) file would mean the built-in 150 x 150, not the file's intent.
  const std::string empty = ::testing::TempDir() + "/empty-neat.yaml";
  std::ofstream(empty) << "# nothing here\n";
  EXPECT_THAT([&] { load_neat_config(empty); }, ThrowsMessage<InvalidInput>(HasSubstr("the file has no settings")))
      << "an empty NEAT config was accepted";
  EXPECT_THAT([&] { load_neat_config(::testing::TempDir()); }, ThrowsMessage<InvalidInput>(HasSubstr("is a directory")))
      << "a directory was read as a config";
}

TEST(NeatConfig, EveryShippedConfigWritesAndReadsBackToTheSameParameters) {
  for (const char* name : {"paper.yaml", "paper-code.yaml", "standard.yaml"}) {
    const NeatConfig c = load_neat_config(kConfigs + name);
    const std::string yaml = neat_config_yaml(c);
    EXPECT_EQ(parse_neat_config(yaml, name), c) << name << ":\n" << yaml;
    EXPECT_EQ(neat_config_yaml(parse_neat_config(yaml, name)), yaml) << "the written form is canonical";
  }
  EXPECT_EQ(parse_neat_config(neat_config_yaml(NeatConfig{})), NeatConfig{});
}

TEST(NeatConfig, TheWrittenFormHoldsEveryFieldOnceAndAChangedFieldShows) {
  NeatConfig c;
  const std::string yaml = neat_config_yaml(c);
  for (const char* key : {"population_size:", "distance_weights: mean", "activations:", "output_activation: sigmoid",
                          "max_connections:", "toggle_enable_rate: 0"}) {
    EXPECT_NE(yaml.find(key), std::string::npos) << key << " in\n" << yaml;
    EXPECT_EQ(yaml.find(key), yaml.rfind(key)) << key << " twice in\n" << yaml;
  }
  c.activations = {Activation::sine, Activation::gaussian};
  c.crossover_rule = CrossoverRule::union_;
  c.perturb_power = 0.1;
  const std::string changed = neat_config_yaml(c);
  EXPECT_NE(changed.find("crossover_rule: union"), std::string::npos) << changed;
  EXPECT_NE(changed.find("- sine\n  - gaussian"), std::string::npos) << changed;
  EXPECT_EQ(parse_neat_config(changed).perturb_power, 0.1) << "a double survives exactly";
  EXPECT_EQ(parse_neat_config(changed), c);
}
