// Every NEAT parameter, loaded from YAML (configs/neat/*.yaml). Probabilities are fractions in
// [0, 1] unless a key says otherwise. Unknown keys and out-of-range values are errors naming
// the key (InvalidInput).
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <taugait/evolution/activation.hpp>
#include <taugait/evolution/genome.hpp>

namespace taugait::evolution {

enum class SelectionScheme {
  species,          // Stanley & Miikkulainen 2002: offspring per species by mean adjusted fitness,
                    // parents from the best `survival_threshold` of their species
  global_roulette,  // the paper's code: drop members below their species' mean, then roulette over
                    // the whole population on shared fitness
  random_search,    // no selection: every generation is drawn afresh from the initial-genome
                    // prior, the baseline that tells learning from the prior (same trial budget)
};
enum class CrossoverRule {
  fitter,  // matching genes from either parent, disjoint and excess from the fitter (NEAT)
  union_,  // matching genes from either parent, disjoint and excess from both (the paper's code)
};
enum class WeightMutationMode {
  gaussian,  // w += N(0, perturb_power), or a reset to U[-init_range, init_range] with reset_rate
  blend,     // w = blend_keep * w + (1 - blend_keep) * U[-1, 1] (the paper's code)
};
enum class DistanceWeights { mean, sum };  // W in delta: mean |dw| (NEAT) or sum (the paper's code)
enum class ActivationScope { hidden, hidden_and_outputs, all };

struct NeatConfig {
  std::uint32_t population_size = 150;
  std::uint32_t generations = 150;

  // Compatibility distance delta = excess*E/N + disjoint*D/N + weight*W
  double excess_coefficient = 1.0;
  double disjoint_coefficient = 1.0;
  double weight_coefficient = 0.4;
  DistanceWeights distance_weights = DistanceWeights::mean;
  std::uint32_t distance_small_genome = 20;  // N = 1 when both genomes have fewer connection genes
  // The paper's code: below that size the weight term is also divided by c3 (when c3 < 1), so
  // small genomes weigh weight differences at 1 instead of c3.
  bool distance_small_weight_adjust = false;
  // The paper's code: excess, disjoint and weight terms over enabled genes only (a gene disabled
  // in one genome counts as absent there).
  bool distance_enabled_only = false;
  double compatibility_threshold = 3.0;
  std::uint32_t target_species = 0;  // 0 = fixed threshold; else move it toward this species count
  double threshold_step = 0.3;
  double threshold_min = 0.3;

  // Selection
  SelectionScheme selection = SelectionScheme::species;
  double survival_threshold = 0.2;    // fraction of a species that may parent (species scheme)
  std::uint32_t species_elitism = 1;  // best genomes copied unchanged per species (0 = none)
  std::uint32_t elitism_min_species_size = 5;
  std::uint32_t stagnation_generations = 15;  // species without improvement lose offspring (0 = never)

  // Reproduction
  double mutation_only_fraction = 0.25;  // children made by mutation alone (Table 1: 25 %)
  double interspecies_mating = 0.001;    // Table 1: 0.1 %
  CrossoverRule crossover_rule = CrossoverRule::fitter;
  bool crossover_weight_mutation = true;         // false: crossover children keep their weights (paper's code)
  double disabled_gene_inherit_disabled = 0.75;  // a gene disabled in either parent stays disabled

  // Weight mutation
  WeightMutationMode weight_mutation = WeightMutationMode::gaussian;
  double weight_mutation_genome_rate = 0.8;      // a child's weights are mutated at all
  double weight_mutation_connection_rate = 0.9;  // then each connection (Table 1: 30 %)
  double perturb_power = 0.5;
  double reset_rate = 0.1;
  double blend_keep = 0.8;
  double weight_limit = 8.0;  // weights are clamped to [-limit, limit]
  double init_range = 1.0;    // new weights U[-init_range, init_range]

  // Structural mutation; a genome is large when it has more than `large_genome_connections`
  // connection genes (Table 1's small/large species).
  double add_node_small = 0.03;
  double add_node_large = 0.03;
  double add_connection_small = 0.05;
  double add_connection_large = 0.05;
  std::uint32_t large_genome_connections = 10;
  // Growth stops here: add-node, add-connection and crossover's union genes are skipped when the
  // child would exceed either (at most kGenomeMaxNodes / kGenomeMaxConnections).
  std::uint32_t max_nodes = kGenomeMaxNodes;
  std::uint32_t max_connections = kGenomeMaxConnections;
  double toggle_enable_rate = 0.0;

  // Activation functions
  std::vector<Activation> activations{Activation::sigmoid};  // drawn from for new and mutated nodes
  double activation_mutation_rate = 0.0;                     // per node (Table 1: 10 %)
  ActivationScope activation_scope = ActivationScope::hidden;
  Activation input_activation = Activation::identity;
  Activation output_activation = Activation::sigmoid;

  bool operator==(const NeatConfig&) const = default;
};

NeatConfig load_neat_config(const std::filesystem::path& file);
NeatConfig parse_neat_config(const std::string& yaml, const std::string& origin = "(string)");
// Every parameter as YAML, one `key: value` per field in the loader's order (doubles exact), so
// parse_neat_config(neat_config_yaml(c)) == c: the canonical form that hashes the parameters.
std::string neat_config_yaml(const NeatConfig& c);

}  // namespace taugait::evolution
