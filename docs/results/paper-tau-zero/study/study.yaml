taugait_study: 1
name: paper-tau-zero
methods: [tau-zero, tau-hyperneat, hyperneat]
runs: 12
generations: 100
population: 100
seed: 1  # run k of every method uses seed + k - 1
description: the paper set-up at the converged physics; tau-zero against tau-HyperNEAT and HyperNEAT
primary_endpoint: last20_mean
neat_config: configs/neat/paper.yaml
config_dir: configs  # paths relative to this file's directory
source_commit: 8e4fed73b8172c783f46170616c8974d07733d5c
setup_fingerprint: fp3 robot/quadratot.urdf=88c7c975 robot/ax12a.yaml=cf1d2bb1 sim/bullet.yaml=bc80e483 sim/trial.yaml=bb4e961a substrate/quadratot.yaml=7a25d0d0
neat_config_hash: fnv1a64:6844247e70a98678
