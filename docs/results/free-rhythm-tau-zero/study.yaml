taugait_study: 1
name: free-rhythm-tau-zero
methods: [tau-hyperneat, tau-zero]
runs: 10
generations: 100
population: 100
seed: 1  # run k of every method uses seed + k - 1
description: free-rhythm's substrate; tau-HyperNEAT against the same CPPNs with every delay forced to 0
primary_endpoint: last20_mean
neat_config: configs/neat/paper.yaml
config_dir: configs  # paths relative to this file's directory
source_commit: 640cf6a9682241fa68f3e0fdb67946a6db9741f2
setup_fingerprint: robot/quadratot.urdf=f3b92aed robot/ax12a.yaml=d867db09 sim/bullet.yaml=9476e929 sim/trial.yaml=c4fe8d06 substrate/quadratot.yaml=f1f40f8e
neat_config_hash: 77d800ae4f9a78c8
