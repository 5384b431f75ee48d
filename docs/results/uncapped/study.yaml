taugait_study: 1
name: uncapped
methods: [hyperneat, tau-hyperneat]
runs: 10
generations: 100
population: 100
seed: 1  # run k of every method uses seed + k - 1
description: F_d = 10 d / 1 m past 1 m, F = F_d F_m / 10 (no fitness ceiling)
primary_endpoint: final_best
neat_config: configs/neat/paper.yaml
config_dir: configs  # paths relative to this file's directory
source_commit: e20ca37e78f147b7fecee9e051353ceb249862ab
setup_fingerprint: robot/quadratot.urdf=f3b92aed robot/ax12a.yaml=d867db09 sim/bullet.yaml=9476e929 sim/trial.yaml=251b031b substrate/quadratot.yaml=9677d326
neat_config_hash: 77d800ae4f9a78c8
