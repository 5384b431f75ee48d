description: dispatch benchmark (short trials)
methods: [hyperneat, tau-hyperneat]
runs: 2
generations: 20
population: 100
seed: 1
primary_endpoint: last20_mean
neat: paper.yaml
overrides:
  trial:
    duration: 2.0
