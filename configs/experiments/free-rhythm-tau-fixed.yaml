# The second delay control on free-rhythm's substrate: tau-HyperNEAT against tau-fixed, its own
# CPPNs whose delay outputs are ignored; each substrate link instead gets a delay fixed by its
# place (uniform over 0..max_delay_ticks, the same in every genome and run). The substrate then has
# delay lines as long as tau-HyperNEAT's, but evolution cannot choose them. free-rhythm-tau-zero
# showed that delays carry tau-HyperNEAT's free-rhythm lead; this tells "any delays give the loop
# memory" (tau-fixed keeps the lead) from "the evolved delays matter" (tau-fixed loses it).
# Its tau-hyperneat runs use free-rhythm's seeds and configs, as in free-rhythm-tau-zero.
description: free-rhythm's substrate; tau-HyperNEAT against the same CPPNs with each delay fixed by the link's place, not evolved
methods: [tau-hyperneat, tau-fixed]
runs: 10
generations: 100
population: 100
seed: 1
primary_endpoint: last20_mean
neat: paper.yaml
overrides:
  substrate:
    oscillator: false
