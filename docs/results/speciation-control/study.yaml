taugait_study: 1
name: speciation-control
methods: [hyperneat, tau-hyperneat]
runs: 10
generations: 100
population: 100
seed: 1  # run k of every method uses seed + k - 1
description: the paper's set-up with a target of 5 species for both methods
primary_endpoint: last20_mean
neat_config: configs/neat/paper.yaml
config_dir: configs  # paths relative to this file's directory
source_commit: e20ca37e78f147b7fecee9e051353ceb249862ab
setup_fingerprint: robot/quadratot.urdf=f3b92aed robot/ax12a.yaml=d867db09 sim/bullet.yaml=9476e929 sim/trial.yaml=c4fe8d06 substrate/quadratot.yaml=9677d326
neat_config_hash: 19a1d8b289ba77ff
