wall_seconds: 9268.6139943790004
evaluations: 240000
workers: 2
parallel_runs: 2
cores: 2
command: scripts/isolated build/bin/taugait experiment run paper --runs 12 --generations 100 --population 100 --seed 1 --out ../studies/paper-12
