# No oscillator: the substrate's sin/cos input cells carry a constant 1 (a bias) instead, so a
# gait's rhythm has to come from the loop output(t) -> input(t + 1) through the substrate, and
# from its delays: the setting tau-HyperNEAT's learned delays are meant for. With the paper's
# drive the rhythm is imposed at exactly the F_m target and the delays have nothing to do.
# (Without any input at all the zero state is an exact equilibrium of the substrate: no genome
# moves and every run stands still at F = F_d(0) = 0.44; a pilot confirmed it.)
description: no sin/cos drive (its cells carry a constant bias); the rhythm must come from recurrence and delays
methods: [hyperneat, tau-hyperneat]
runs: 10
generations: 100
population: 100
seed: 1
primary_endpoint: last20_mean
neat: paper.yaml
overrides:
  substrate:
    oscillator: false
