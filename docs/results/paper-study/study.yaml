taugait_study: 1
name: paper
methods: [hyperneat, tau-hyperneat]
runs: 5
generations: 100
population: 100
seed: 1  # run k of every method uses seed + k - 1
neat_config: ../../../configs/neat/paper.yaml
config_dir: ../../../configs  # paths relative to this file's directory
