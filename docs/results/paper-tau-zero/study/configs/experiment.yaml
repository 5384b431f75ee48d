# The paper set-up's open question: in paper-12, HyperNEAT's populations have the higher mean F.
# Is that tau-HyperNEAT's delays, or its larger CPPN (4 outputs instead of 2)? tau-zero evolves
# exactly tau-HyperNEAT's CPPNs with every substrate delay forced to 0. All three arms are rerun
# at the current physics (paper-12 ran at 480 Hz) on paper-12's seeds 1-12. tau-zero is listed
# first: it is the reference of both pre-registered comparisons
# (docs/results/paper-tau-zero/PREREGISTRATION.md).
description: the paper set-up at the converged physics; tau-zero against tau-HyperNEAT and HyperNEAT
methods: [tau-zero, tau-hyperneat, hyperneat]
runs: 12
generations: 100
population: 100
seed: 1
primary_endpoint: last20_mean
neat: paper.yaml
