# The paper's study as its code ran it, where the code differs from the text: the reference NEAT
# (configs/neat/paper-code.yaml: small-genome distance adjustment, roulette over the population,
# union crossover, blend mutation) and the code's trial (direction changes/s against 2.64, motors
# at 40 Hz as the mean of 4 ticks, distance from 1 s, a still leg failing the trial).
description: the paper's code rather than its text (NEAT and trial)
methods: [hyperneat, tau-hyperneat]
runs: 5
generations: 100
population: 100
seed: 1
primary_endpoint: last20_mean
neat: paper-code.yaml
overrides:
  trial:
    frequency_unit: reversals
    target_frequency: 2.64
    command_averaging: 4
    distance_window_start: 1.0
    still_leg_fails: true
