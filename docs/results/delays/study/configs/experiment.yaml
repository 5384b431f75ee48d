# The decisive delay study: do learned delays help a substrate find a gait whose rhythm it must make
# itself, and is it the delays being learned, delays at all, or any memory in the substrate?
# Free rhythm (no sin/cos drive), the converged physics of configs/sim/bullet.yaml (800 Hz), and the
# sustained frequency rule, under which a rhythm that rings down scores as the still leg it becomes
# (with the paper code's still-leg rule). Five arms, the same seeds:
#   tau-hyperneat    learned delays (the method under test);
#   hyperneat        no delays, no memory but the one-tick output -> input loop;
#   tau-zero         tau-HyperNEAT's CPPNs, every delay forced to 0 (the extra CPPN outputs alone);
#   tau-fixed        its CPPNs, each link's delay fixed by the link's place (delays, not learned);
#   hyperneat-leaky  HyperNEAT on leaky-integrator nodes, time constant 5 ticks (memory, no delays).
# The primary endpoint, the four comparisons and their Holm correction are fixed before any run in
# docs/results/delays/PREREGISTRATION.md.
description: free rhythm, 800 Hz physics, sustained F_m; tau-HyperNEAT against no delays, zero delays, fixed delays and leaky memory
methods: [tau-hyperneat, hyperneat, tau-zero, tau-fixed, hyperneat-leaky]
runs: 12
generations: 100
population: 100
seed: 1
primary_endpoint: robust_top10
neat: paper.yaml
overrides:
  substrate:
    oscillator: false
  trial:
    frequency_rule: sustained
    still_leg_fails: true
