#include <taugait/evolution/neat_config.hpp>

#include <yaml-cpp/yaml.h>

#include <taugait/config/field_reader.hpp>
#include <taugait/config/field_visitor.hpp>
#include <taugait/config/input_file.hpp>

#include <concepts>
#include <cstdint>
#include <map>
#include <string>
#include <type_traits>
#include <vector>

#include <taugait/evolution/errors.hpp>

namespace taugait::evolution {

namespace {

const std::map<std::string, Activation>& activation_names() {
  static const std::map<std::string, Activation> names = [] {
    std::map<std::string, Activation> m;
    for (const Activation a : kAllActivations) m[std::string(activation_name(a))] = a;
    return m;
  }();
  return names;
}

// NeatConfig's fields, each listed once: the reader and the writer (neat_config_yaml) visit this
// list, so a field added here is read and written alike, and a key not in it is refused.
template <class Visitor, class C>
requires std::same_as<std::remove_const_t<C>, NeatConfig>
void visit_fields(Visitor& v, C& c) {
  static const std::map<std::string, DistanceWeights> distance_weights{{"mean", DistanceWeights::mean},
                                                                       {"sum", DistanceWeights::sum}};
  static const std::map<std::string, SelectionScheme> selections{{"species", SelectionScheme::species},
                                                                 {"global_roulette", SelectionScheme::global_roulette},
                                                                 {"random_search", SelectionScheme::random_search}};
  static const std::map<std::string, CrossoverRule> crossover_rules{{"fitter", CrossoverRule::fitter},
                                                                    {"union", CrossoverRule::union_}};
  static const std::map<std::string, WeightMutationMode> weight_mutations{{"gaussian", WeightMutationMode::gaussian},
                                                                          {"blend", WeightMutationMode::blend}};
  static const std::map<std::string, ActivationScope> scopes{
      {"hidden", ActivationScope::hidden},
      {"hidden_and_outputs", ActivationScope::hidden_and_outputs},
      {"all", ActivationScope::all}};
  const auto& activations = activation_names();
  v.count("population_size", c.population_size, 2, 100000);
  v.count("generations", c.generations, 1, 1000000);
  v.number("excess_coefficient", c.excess_coefficient, 0, 100);
  v.number("disjoint_coefficient", c.disjoint_coefficient, 0, 100);
  v.number("weight_coefficient", c.weight_coefficient, 0, 100);
  v.choice("distance_weights", c.distance_weights, distance_weights);
  v.count("distance_small_genome", c.distance_small_genome, 0, 1000000);
  v.flag("distance_small_weight_adjust", c.distance_small_weight_adjust);
  v.flag("distance_enabled_only", c.distance_enabled_only);
  v.number("compatibility_threshold", c.compatibility_threshold, 0, 1e6);
  v.count("target_species", c.target_species, 0, 100000);
  v.number("threshold_step", c.threshold_step, 0, 1e6);
  v.number("threshold_min", c.threshold_min, 0, 1e6);
  v.choice("selection", c.selection, selections);
  v.number("survival_threshold", c.survival_threshold, 0, 1);
  v.count("species_elitism", c.species_elitism, 0, 100000);
  v.count("elitism_min_species_size", c.elitism_min_species_size, 0, 100000);
  v.count("stagnation_generations", c.stagnation_generations, 0, 1000000);
  v.number("mutation_only_fraction", c.mutation_only_fraction, 0, 1);
  v.number("interspecies_mating", c.interspecies_mating, 0, 1);
  v.choice("crossover_rule", c.crossover_rule, crossover_rules);
  v.flag("crossover_weight_mutation", c.crossover_weight_mutation);
  v.number("disabled_gene_inherit_disabled", c.disabled_gene_inherit_disabled, 0, 1);
  v.choice("weight_mutation", c.weight_mutation, weight_mutations);
  v.number("weight_mutation_genome_rate", c.weight_mutation_genome_rate, 0, 1);
  v.number("weight_mutation_connection_rate", c.weight_mutation_connection_rate, 0, 1);
  v.number("perturb_power", c.perturb_power, 0, 1e3);
  v.number("reset_rate", c.reset_rate, 0, 1);
  v.number("blend_keep", c.blend_keep, 0, 1);
  v.number("weight_limit", c.weight_limit, 0, 1e6);
  v.number("init_range", c.init_range, 0, 1e6);
  v.number("add_node_small", c.add_node_small, 0, 1);
  v.number("add_node_large", c.add_node_large, 0, 1);
  v.number("add_connection_small", c.add_connection_small, 0, 1);
  v.number("add_connection_large", c.add_connection_large, 0, 1);
  v.count("large_genome_connections", c.large_genome_connections, 0, 1000000);
  v.count("max_nodes", c.max_nodes, 1, static_cast<int>(kGenomeMaxNodes));
  v.count("max_connections", c.max_connections, 1, static_cast<int>(kGenomeMaxConnections));
  v.number("toggle_enable_rate", c.toggle_enable_rate, 0, 1);
  v.choices("activations", c.activations, activations);
  v.number("activation_mutation_rate", c.activation_mutation_rate, 0, 1);
  v.choice("activation_scope", c.activation_scope, scopes);
  v.choice("input_activation", c.input_activation, activations);
  v.choice("output_activation", c.output_activation, activations);
}

// A member added to NeatConfig must join the list above: its size (x86-64) with the fields listed.
static_assert(sizeof(NeatConfig) == 304, "NeatConfig changed: list the new field in its visit_fields");

}  // namespace

NeatConfig parse_neat_config(const std::string& yaml, const std::string& origin) {
  YAML::Node root;
  try {
    root = config::load_text(yaml, origin);
  } catch (const config::ConfigError& e) {
    throw InvalidInput(e.what());
  }
  NeatConfig c;
  try {
    config::FieldReader r(root, origin);
    config::ReadFields read{r};
    visit_fields(read, c);
    r.finish();
    if (c.threshold_min > c.compatibility_threshold) r.fail("threshold_min", "is above compatibility_threshold");
  } catch (const config::ConfigError& e) {
    throw InvalidInput(e.what());  // one error type for evolution's callers
  }
  return c;
}

std::string neat_config_yaml(const NeatConfig& c) {
  YAML::Node map(YAML::NodeType::Map);
  config::WriteFields write{map};
  visit_fields(write, c);
  YAML::Emitter out;
  out << map;
  return std::string(out.c_str()) + "\n";
}

NeatConfig load_neat_config(const std::filesystem::path& file) {
  const std::string text = config::read_input_file_or_throw<InvalidInput>(file, config::kMaxConfigBytes, "NEAT config");
  try {
    config::load_settings(text, file.string());  // refuses an empty file, which would mean 150 x 150 defaults
  } catch (const config::ConfigError& e) {
    throw InvalidInput(e.what());
  }
  return parse_neat_config(text, file.string());
}

}  // namespace taugait::evolution
