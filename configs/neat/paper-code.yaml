# The paper's experiment as its code ran it (mjescobar/NEAT v2 with the Quadratot run files;
# as read from that code). Differences from paper.yaml:
# - add-node/add-connection rates: the code uses only the LARGER_* keys, for every genome:
#   add node 0.0006, add connection 0.0009 (not Table 1's 0.0008/0.0006 split);
# - the distance: W is a sum, N = 1 up to 10 genes, and up to 10 genes the weight term is also
#   divided by c3 (so HyperNEAT's 10-gene CPPNs weigh |dw| at 1, tau-HyperNEAT's 20-gene ones
#   at 0.4); excess, disjoint and weights count enabled genes only;
# - selection: drop members below their species' mean, roulette over the whole population on
#   shared fitness, no elitism, no stagnation;
# - crossover takes the union of both parents' genes; crossover children keep their weights;
# - weight mutation is the mean-reverting blend w = 0.8 w + 0.2 U[-1, 1].
# Not reproduced: the identity-function bug (x < -1 -> +1) and the back-link evaluation bug.
population_size: 100
generations: 100
mutation_only_fraction: 0.25
interspecies_mating: 0.001
add_node_small: 0.0006
add_node_large: 0.0006
add_connection_small: 0.0009
add_connection_large: 0.0009
large_genome_connections: 10
weight_mutation_genome_rate: 1.0
weight_mutation_connection_rate: 0.3
activation_mutation_rate: 0.1
excess_coefficient: 1.0
disjoint_coefficient: 1.0
weight_coefficient: 0.4
distance_weights: sum
distance_small_genome: 11
distance_small_weight_adjust: true
distance_enabled_only: true
compatibility_threshold: 6.0
target_species: 0
selection: global_roulette
species_elitism: 0
stagnation_generations: 0
crossover_rule: union
crossover_weight_mutation: false
disabled_gene_inherit_disabled: 1.0  # the code keeps a disabled parent gene disabled
weight_mutation: blend
blend_keep: 0.8
weight_limit: 1.0
init_range: 1.0
activations: [gaussian, sigmoid, sine, cosine, identity]
activation_scope: all
input_activation: sigmoid
output_activation: sigmoid
