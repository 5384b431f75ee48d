#include <taugait/evolution/neat_config.hpp>

#include <yaml-cpp/yaml.h>

#include <taugait/config/field_reader.hpp>
#include <taugait/config/input_file.hpp>

#include <fstream>
#include <sstream>

#include <taugait/evolution/errors.hpp>

namespace taugait::evolution {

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
    auto prob = [&](const char* key, double& field) { field = r.number(key, field, 0, 1); };
    auto whole = [&](const char* key, std::uint32_t& field, int lo, int hi) {
      field = static_cast<std::uint32_t>(r.integer(key, static_cast<int>(field), lo, hi));
    };
    auto activation = [&](const char* key, Activation& field) {
      const YAML::Node n = r.node(key);
      if (!n) return;
      const auto a = activation_from_name(n.IsScalar() ? n.Scalar() : "");
      if (!a) r.fail(key, "'" + (n.IsScalar() ? n.Scalar() : std::string()) + "' is not an activation function");
      field = *a;
    };
    whole("population_size", c.population_size, 2, 100000);
    whole("generations", c.generations, 1, 1000000);
    c.excess_coefficient = r.number("excess_coefficient", c.excess_coefficient, 0, 100);
    c.disjoint_coefficient = r.number("disjoint_coefficient", c.disjoint_coefficient, 0, 100);
    c.weight_coefficient = r.number("weight_coefficient", c.weight_coefficient, 0, 100);
    c.distance_weights = r.choice<DistanceWeights>("distance_weights", c.distance_weights,
                                                   {{"mean", DistanceWeights::mean}, {"sum", DistanceWeights::sum}});
    whole("distance_small_genome", c.distance_small_genome, 0, 1000000);
    c.distance_small_weight_adjust = r.flag("distance_small_weight_adjust", c.distance_small_weight_adjust);
    c.distance_enabled_only = r.flag("distance_enabled_only", c.distance_enabled_only);
    c.compatibility_threshold = r.number("compatibility_threshold", c.compatibility_threshold, 0, 1e6);
    whole("target_species", c.target_species, 0, 100000);
    c.threshold_step = r.number("threshold_step", c.threshold_step, 0, 1e6);
    c.threshold_min = r.number("threshold_min", c.threshold_min, 0, 1e6);
    c.selection = r.choice<SelectionScheme>("selection", c.selection,
                                            {{"species", SelectionScheme::species},
                                             {"global_roulette", SelectionScheme::global_roulette},
                                             {"random_search", SelectionScheme::random_search}});
    prob("survival_threshold", c.survival_threshold);
    whole("species_elitism", c.species_elitism, 0, 100000);
    whole("elitism_min_species_size", c.elitism_min_species_size, 0, 100000);
    whole("stagnation_generations", c.stagnation_generations, 0, 1000000);
    prob("mutation_only_fraction", c.mutation_only_fraction);
    prob("interspecies_mating", c.interspecies_mating);
    c.crossover_rule = r.choice<CrossoverRule>("crossover_rule", c.crossover_rule,
                                               {{"fitter", CrossoverRule::fitter}, {"union", CrossoverRule::union_}});
    c.crossover_weight_mutation = r.flag("crossover_weight_mutation", c.crossover_weight_mutation);
    prob("disabled_gene_inherit_disabled", c.disabled_gene_inherit_disabled);
    c.weight_mutation = r.choice<WeightMutationMode>(
        "weight_mutation", c.weight_mutation,
        {{"gaussian", WeightMutationMode::gaussian}, {"blend", WeightMutationMode::blend}});
    prob("weight_mutation_genome_rate", c.weight_mutation_genome_rate);
    prob("weight_mutation_connection_rate", c.weight_mutation_connection_rate);
    c.perturb_power = r.number("perturb_power", c.perturb_power, 0, 1e3);
    prob("reset_rate", c.reset_rate);
    prob("blend_keep", c.blend_keep);
    c.weight_limit = r.number("weight_limit", c.weight_limit, 0, 1e6);
    c.init_range = r.number("init_range", c.init_range, 0, 1e6);
    prob("add_node_small", c.add_node_small);
    prob("add_node_large", c.add_node_large);
    prob("add_connection_small", c.add_connection_small);
    prob("add_connection_large", c.add_connection_large);
    whole("large_genome_connections", c.large_genome_connections, 0, 1000000);
    whole("max_nodes", c.max_nodes, 1, kGenomeMaxNodes);
    whole("max_connections", c.max_connections, 1, kGenomeMaxConnections);
    prob("toggle_enable_rate", c.toggle_enable_rate);
    if (const YAML::Node list = r.node("activations")) {
      if (!list.IsSequence() || list.size() == 0)
        r.fail("activations", "expected a non-empty list of activation functions");
      c.activations.clear();
      for (const auto& a : list) {
        const auto f = activation_from_name(a.IsScalar() ? a.Scalar() : "");
        if (!f)
          r.fail("activations", "'" + (a.IsScalar() ? a.Scalar() : std::string()) + "' is not an activation function");
        c.activations.push_back(*f);
      }
    }
    prob("activation_mutation_rate", c.activation_mutation_rate);
    c.activation_scope = r.choice<ActivationScope>("activation_scope", c.activation_scope,
                                                   {{"hidden", ActivationScope::hidden},
                                                    {"hidden_and_outputs", ActivationScope::hidden_and_outputs},
                                                    {"all", ActivationScope::all}});
    activation("input_activation", c.input_activation);
    activation("output_activation", c.output_activation);
    r.finish();
    if (c.threshold_min > c.compatibility_threshold) r.fail("threshold_min", "is above compatibility_threshold");
  } catch (const config::ConfigError& e) {
    throw InvalidInput(e.what());  // one error type for evolution's callers
  }
  return c;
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
