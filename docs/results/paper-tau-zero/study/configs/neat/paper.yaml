# NEAT as the seed paper specifies it: Table 1 exactly, and Stanley & Miikkulainen (2002) where
# the paper is silent ("a custom version of NEAT according to the algorithm described in [1]").
#
# Units: every probability here is a FRACTION in [0, 1]. Table 1 prints percentages; the paper's
# code compares its values directly with rand()/RAND_MAX, so "0.08 %" is 0.0008. The one value
# the code stores in percent ("25" for 25 %) is written here as the fraction 0.25.
# configs/neat/paper-code.yaml is the same experiment with the paper's code's deviations.

population_size: 100                 # Table 1: organisms per generation
generations: 100                     # Table 1: number of generations
mutation_only_fraction: 0.25         # Table 1: 25 % of children by mutation only (no crossover)
interspecies_mating: 0.001           # Table 1: 0.1 % reproduction between species
add_node_small: 0.0008               # Table 1: 0.08 % add node, small species (*)
add_node_large: 0.0006               # Table 1: 0.06 % add node, large species (**)
add_connection_small: 0.0008         # Table 1: 0.08 % add connection, small species (*)
add_connection_large: 0.0006         # Table 1: 0.06 % add connection, large species (**)
large_genome_connections: 10         # Table 1: "large" = more than 10 connections (per genome)
weight_mutation_genome_rate: 1.0     # every mutated child's weights are considered ...
weight_mutation_connection_rate: 0.3 # ... each connection with Table 1's 30 %
activation_mutation_rate: 0.1        # Table 1: 10 % change of node function, per node

# Not in Table 1. Speciation with the paper's code's coefficients and threshold (its Quadratot run
# files): c1, c2, c3 = 1, 1, 0.4 (Stanley's values), threshold 6, and two of the code's distance
# rules: W = SUM of |dw| over matching genes, N = 1 up to 10 genes. The threshold of 6 only
# separates species with that sum (two random 20-link CPPNs: delta ~ 0.4 * 13.3 = 5.3); with
# Stanley's mean |dw| every genome would fall into one species. NOT the code's small-genome
# adjustment (weight term / c3 up to 10 genes) nor its enabled-genes-only rule: those are in
# paper-code.yaml. Without the adjustment HyperNEAT's 10-gene CPPNs (W summed over 10 genes)
# are about half as far apart as tau-HyperNEAT's 20-gene ones, so HyperNEAT runs form fewer
# species: a difference between the methods that comes from the gene count, not from delays.
excess_coefficient: 1.0
disjoint_coefficient: 1.0
weight_coefficient: 0.4
distance_weights: sum
distance_small_genome: 11
compatibility_threshold: 6.0
target_species: 0                    # fixed threshold
# Not in Table 1: Stanley's selection (species | global_roulette, the paper code's | random_search, no
# selection: each generation drawn afresh from the initial prior, a baseline).
selection: species
survival_threshold: 0.2
species_elitism: 1                   # Stanley: champion of each species of more than 5 copied
elitism_min_species_size: 6
stagnation_generations: 15
crossover_rule: fitter
crossover_weight_mutation: true
disabled_gene_inherit_disabled: 0.75
weight_mutation: gaussian            # Stanley: perturb, or reset with 10 %
perturb_power: 0.5
reset_rate: 0.1
weight_limit: 8.0
init_range: 1.0
# CPPN functions of the paper's code; like it, function changes may hit input and output nodes.
activations: [gaussian, sigmoid, sine, cosine, identity]
activation_scope: all
input_activation: sigmoid            # the paper's code: seed genomes are all sigmoid
output_activation: sigmoid
