taugait_study: 1
name: delays-random-search
methods: [tau-hyperneat, hyperneat]
runs: 5
generations: 100
population: 100
seed: 1  # run k of every method uses seed + k - 1
description: the delays set-up with no selection, each generation drawn from the initial prior (random search)
primary_endpoint: robust_top10
neat_config: configs/neat/paper.yaml
config_dir: configs  # paths relative to this file's directory
source_commit: bb75f1590e0bfef3a1926a8cec6dcf27de1d4e52
setup_fingerprint: fp3 robot/quadratot.urdf=88c7c975 robot/ax12a.yaml=cf1d2bb1 sim/bullet.yaml=bc80e483 sim/trial.yaml=9b0de245 substrate/quadratot.yaml=746b0bf8
neat_config_hash: fnv1a64:f20272e4b84ce922
