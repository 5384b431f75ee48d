taugait_study: 1
name: delays
methods: [tau-hyperneat, hyperneat, tau-zero, tau-fixed, hyperneat-leaky]
runs: 12
generations: 100
population: 100
seed: 1  # run k of every method uses seed + k - 1
description: free rhythm, 800 Hz physics, sustained F_m; tau-HyperNEAT against no delays, zero delays, fixed delays and leaky memory
primary_endpoint: robust_top10
neat_config: configs/neat/paper.yaml
config_dir: configs  # paths relative to this file's directory
source_commit: d7754b214ff3742ce3d2b8270618509f02512b82
setup_fingerprint: fp3 robot/quadratot.urdf=88c7c975 robot/ax12a.yaml=cf1d2bb1 sim/bullet.yaml=bc80e483 sim/trial.yaml=9b0de245 substrate/quadratot.yaml=746b0bf8
neat_config_hash: fnv1a64:7da7a7261a907282
