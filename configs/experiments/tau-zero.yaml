# The control for "two more CPPN outputs" against "learned delays": tau-zero evolves exactly
# tau-HyperNEAT's CPPNs (4 outputs, the same gene counts, so the same speciation) but every
# substrate delay is forced to 0. tau-HyperNEAT vs tau-zero on the same seeds isolates the delays.
description: tau-HyperNEAT against its own CPPNs with every delay forced to 0
methods: [tau-hyperneat, tau-zero]
runs: 10
generations: 100
population: 100
seed: 1
primary_endpoint: last20_mean
neat: paper.yaml
