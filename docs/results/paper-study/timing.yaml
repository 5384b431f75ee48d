wall_seconds: 2972.18105745
evaluations: 100000
workers: 2
parallel_runs: 2
cores: 2
command: scripts/isolated build/bin/taugait experiment paper --runs 5 --generations 100 --population 100 --seed 1 --out studies/paper-s1
