# The speciation control: the paper's study with the compatibility threshold adjusted each
# generation to hold 5 species in both methods. In the paper's set-up the distance counts genes,
# and tau-HyperNEAT's CPPNs have twice HyperNEAT's (20 against 10), so tau runs split into more
# species (7-10 against 2-4), which changes selection and confounds the population mean F.
description: the paper's set-up with a target of 5 species for both methods
methods: [hyperneat, tau-hyperneat]
runs: 10
generations: 100
population: 100
seed: 1
primary_endpoint: last20_mean
neat: paper.yaml
overrides:
  neat:
    target_species: 5
