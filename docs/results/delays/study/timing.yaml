wall_seconds: 24900.262493487
evaluations: 446800
workers: 2
parallel_runs: 2
cores: 2
command: scripts/isolated build/bin/taugait experiment run delays --runs 12 --generations 100 --population 100 --seed 1 --out docs/results/delays/study
