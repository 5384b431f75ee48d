wall_seconds: 12295.380297508
evaluations: 230500
workers: 2
parallel_runs: 2
cores: 2
command: scripts/isolated build/bin/taugait experiment run delays --runs 12 --generations 100 --population 100 --seed 1 --out docs/results/delays/study
