# The seed paper's study (section 4, Table 1): HyperNEAT against tau-HyperNEAT on the Quadratot,
# 100 generations of 100 genomes, with the configs as they are. The paper ran 5 runs per method;
# `taugait experiment run paper --runs 12` is the larger study.
description: the paper's set-up (Table 1, sin/cos drive at the F_m target, F capped at 10)
methods: [hyperneat, tau-hyperneat]
runs: 5
generations: 100
population: 100
seed: 1
primary_endpoint: last20_mean  # fixed before the runs: every champion reaches the F = 10 ceiling
neat: paper.yaml
