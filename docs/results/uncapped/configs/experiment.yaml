# F_d stops saturating at 1 m: past the target it is 10 per target distance, and F = F_d F_m / 10
# (min(F_d, F_m) would still cap F at F_m <= 10). Champions can then keep improving, so the best
# F of the last generation tells the methods apart where the paper's ceiling makes it a tie.
description: F_d = 10 d / 1 m past 1 m, F = F_d F_m / 10 (no fitness ceiling)
methods: [hyperneat, tau-hyperneat]
runs: 10
generations: 100
population: 100
seed: 1
primary_endpoint: final_best
neat: paper.yaml
overrides:
  trial:
    distance_cap: false
    combine: product
