wall_seconds: 19916.158702672001
evaluations: 377400
workers: 2
parallel_runs: 2
cores: 2
command: scripts/isolated build/bin/taugait experiment run delays --runs 12 --generations 100 --population 100 --seed 1 --out docs/results/delays/study
