#include <taugait/evolution/neat_config.hpp>

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>

#include <taugait/evolution/errors.hpp>

namespace taugait::evolution {

namespace {

struct Loader {
  std::string origin;
  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    throw InvalidInput(origin + ": key '" + key + "': " + what);
  }
  double number(const std::string& key, const YAML::Node& n, double lo, double hi) const {
    double v = 0;
    try {
      v = n.as<double>();
    } catch (const YAML::Exception&) {
      fail(key, "expected a number, got '" + (n.IsScalar() ? n.Scalar() : std::string("a non-scalar")) + "'");
    }
    if (!std::isfinite(v) || v < lo || v > hi) {
      std::ostringstream s;
      s << "value " << v << " is outside [" << lo << ", " << hi << "]";
      fail(key, s.str());
    }
    return v;
  }
  std::uint32_t count(const std::string& key, const YAML::Node& n, std::uint32_t lo, std::uint32_t hi) const {
    const double v = number(key, n, lo, hi);
    if (v != std::floor(v)) fail(key, "expected a whole number");
    return static_cast<std::uint32_t>(v);
  }
  bool flag(const std::string& key, const YAML::Node& n) const {
    try {
      return n.as<bool>();
    } catch (const YAML::Exception&) {
      fail(key, "expected true or false");
    }
  }
  template <class E>
  E choice(const std::string& key, const YAML::Node& n, const std::map<std::string, E>& options) const {
    const std::string s = n.IsScalar() ? n.Scalar() : "";
    auto it = options.find(s);
    if (it == options.end()) {
      std::string known;
      for (const auto& [k, v] : options) known += (known.empty() ? "" : ", ") + k;
      fail(key, "'" + s + "' is not one of " + known);
    }
    return it->second;
  }
  Activation activation(const std::string& key, const YAML::Node& n) const {
    const auto a = activation_from_name(n.IsScalar() ? n.Scalar() : "");
    if (!a) fail(key, "'" + (n.IsScalar() ? n.Scalar() : std::string()) + "' is not an activation function");
    return *a;
  }
};

}  // namespace

NeatConfig parse_neat_config(const std::string& yaml, const std::string& origin) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml);
  } catch (const YAML::Exception& e) {
    throw InvalidInput(origin + ": not YAML: " + e.what());
  }
  if (root.IsNull()) return {};
  if (!root.IsMap()) throw InvalidInput(origin + ": expected a mapping of NEAT parameters");
  NeatConfig c;
  Loader L{origin};
  using Setter = std::function<void(const std::string&, const YAML::Node&)>;
  auto prob = [&](double& field) -> Setter {
    return [&](const std::string& k, const YAML::Node& n) { field = L.number(k, n, 0, 1); };
  };
  auto positive = [&](double& field, double hi) -> Setter {
    return [&, hi](const std::string& k, const YAML::Node& n) { field = L.number(k, n, 0, hi); };
  };
  auto whole = [&](std::uint32_t& field, std::uint32_t lo, std::uint32_t hi) -> Setter {
    return [&, lo, hi](const std::string& k, const YAML::Node& n) { field = L.count(k, n, lo, hi); };
  };
  const std::map<std::string, Setter> keys{
      {"population_size", whole(c.population_size, 2, 100000)},
      {"generations", whole(c.generations, 1, 1000000)},
      {"excess_coefficient", positive(c.excess_coefficient, 100)},
      {"disjoint_coefficient", positive(c.disjoint_coefficient, 100)},
      {"weight_coefficient", positive(c.weight_coefficient, 100)},
      {"distance_weights",
       [&](const std::string& k, const YAML::Node& n) {
         c.distance_weights =
             L.choice<DistanceWeights>(k, n, {{"mean", DistanceWeights::mean}, {"sum", DistanceWeights::sum}});
       }},
      {"distance_small_genome", whole(c.distance_small_genome, 0, 1000000)},
      {"compatibility_threshold", positive(c.compatibility_threshold, 1e6)},
      {"target_species", whole(c.target_species, 0, 100000)},
      {"threshold_step", positive(c.threshold_step, 1e6)},
      {"threshold_min", positive(c.threshold_min, 1e6)},
      {"selection",
       [&](const std::string& k, const YAML::Node& n) {
         c.selection = L.choice<SelectionScheme>(
             k, n, {{"species", SelectionScheme::species}, {"global_roulette", SelectionScheme::global_roulette}});
       }},
      {"survival_threshold", prob(c.survival_threshold)},
      {"species_elitism", whole(c.species_elitism, 0, 100000)},
      {"elitism_min_species_size", whole(c.elitism_min_species_size, 0, 100000)},
      {"stagnation_generations", whole(c.stagnation_generations, 0, 1000000)},
      {"mutation_only_fraction", prob(c.mutation_only_fraction)},
      {"interspecies_mating", prob(c.interspecies_mating)},
      {"crossover_rule",
       [&](const std::string& k, const YAML::Node& n) {
         c.crossover_rule =
             L.choice<CrossoverRule>(k, n, {{"fitter", CrossoverRule::fitter}, {"union", CrossoverRule::union_}});
       }},
      {"crossover_weight_mutation",
       [&](const std::string& k, const YAML::Node& n) { c.crossover_weight_mutation = L.flag(k, n); }},
      {"disabled_gene_inherit_disabled", prob(c.disabled_gene_inherit_disabled)},
      {"weight_mutation",
       [&](const std::string& k, const YAML::Node& n) {
         c.weight_mutation = L.choice<WeightMutationMode>(
             k, n, {{"gaussian", WeightMutationMode::gaussian}, {"blend", WeightMutationMode::blend}});
       }},
      {"weight_mutation_genome_rate", prob(c.weight_mutation_genome_rate)},
      {"weight_mutation_connection_rate", prob(c.weight_mutation_connection_rate)},
      {"perturb_power", positive(c.perturb_power, 1e3)},
      {"reset_rate", prob(c.reset_rate)},
      {"blend_keep", prob(c.blend_keep)},
      {"weight_limit", positive(c.weight_limit, 1e6)},
      {"init_range", positive(c.init_range, 1e6)},
      {"add_node_small", prob(c.add_node_small)},
      {"add_node_large", prob(c.add_node_large)},
      {"add_connection_small", prob(c.add_connection_small)},
      {"add_connection_large", prob(c.add_connection_large)},
      {"large_genome_connections", whole(c.large_genome_connections, 0, 1000000)},
      {"toggle_enable_rate", prob(c.toggle_enable_rate)},
      {"activations",
       [&](const std::string& k, const YAML::Node& n) {
         if (!n.IsSequence() || n.size() == 0) L.fail(k, "expected a non-empty list of activation functions");
         c.activations.clear();
         for (const auto& a : n) c.activations.push_back(L.activation(k, a));
       }},
      {"activation_mutation_rate", prob(c.activation_mutation_rate)},
      {"activation_scope",
       [&](const std::string& k, const YAML::Node& n) {
         c.activation_scope = L.choice<ActivationScope>(k, n,
                                                        {{"hidden", ActivationScope::hidden},
                                                         {"hidden_and_outputs", ActivationScope::hidden_and_outputs},
                                                         {"all", ActivationScope::all}});
       }},
      {"input_activation", [&](const std::string& k, const YAML::Node& n) { c.input_activation = L.activation(k, n); }},
      {"output_activation",
       [&](const std::string& k, const YAML::Node& n) { c.output_activation = L.activation(k, n); }},
  };
  for (const auto& kv : root) {
    const std::string key = kv.first.as<std::string>();
    auto it = keys.find(key);
    if (it == keys.end()) L.fail(key, "unknown NEAT parameter");
    it->second(key, kv.second);
  }
  if (c.threshold_min > c.compatibility_threshold) {
    L.fail("threshold_min", "is above compatibility_threshold");
  }
  return c;
}

NeatConfig load_neat_config(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw InvalidInput("cannot read NEAT config '" + file.string() + "'");
  std::stringstream s;
  s << in.rdbuf();
  return parse_neat_config(s.str(), file.string());
}

}  // namespace taugait::evolution
