# The random-search baseline of the delays study: the same set-up (free rhythm, 800 Hz, sustained
# F_m with the still-leg rule) and the same trial budget (100 generations x 100 genomes), but no
# selection: every generation is drawn afresh from the initial-genome prior, as generation 0 is.
# What evolution adds to what each method's prior gives for free. Free-rhythm's random tau genomes
# of generation 0 already matched HyperNEAT's best of generation 99; this asks it at full budget.
# Its runs use the delays study's seeds 1-5, and its endpoint is the delays study's robust_top10,
# so its runs can be read against the delays study's (an exploratory comparison: the delays
# pre-registration does not include it).
description: the delays set-up with no selection, each generation drawn from the initial prior (random search)
methods: [tau-hyperneat, hyperneat]
runs: 5
generations: 100
population: 100
seed: 1
primary_endpoint: robust_top10
neat: paper.yaml
overrides:
  neat:
    selection: random_search
  substrate:
    oscillator: false
  trial:
    frequency_rule: sustained
    still_leg_fails: true
