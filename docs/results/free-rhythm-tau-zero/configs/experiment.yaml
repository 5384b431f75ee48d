# The delay control in the setting where delays can matter: free-rhythm's substrate (no sin/cos
# drive), tau-HyperNEAT against tau-zero, its own CPPNs with every substrate delay forced to 0.
# Same genomes, outputs and gene counts (so the same speciation); the one difference is whether
# the decoded delays act. If tau-HyperNEAT's free-rhythm lead over HyperNEAT comes from its delays,
# tau-zero loses it; if it comes from the extra CPPN outputs or speciation, tau-zero keeps it.
# Its tau-hyperneat runs use free-rhythm's seeds and configs: they must equal free-rhythm's
# tau-hyperneat runs, generation for generation (a reproducibility check across studies).
description: free-rhythm's substrate; tau-HyperNEAT against the same CPPNs with every delay forced to 0
methods: [tau-hyperneat, tau-zero]
runs: 10
generations: 100
population: 100
seed: 1
primary_endpoint: last20_mean
neat: paper.yaml
overrides:
  substrate:
    oscillator: false
