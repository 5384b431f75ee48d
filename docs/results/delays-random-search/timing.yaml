wall_seconds: 2955.5951202350002
evaluations: 100000
workers: 2
parallel_runs: 2
cores: 2
command: scripts/isolated build/bin/taugait experiment run delays-random-search --runs 5 --generations 100 --population 100 --seed 1 --out docs/results/delays-random-search
