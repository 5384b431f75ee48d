wall_seconds: 30738.098872248
evaluations: 600000
workers: 2
parallel_runs: 2
cores: 2
command: scripts/isolated build/bin/taugait experiment run delays --runs 12 --generations 100 --population 100 --seed 1 --out docs/results/delays/study
