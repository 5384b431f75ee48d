wall_seconds: 16972.070831296998
evaluations: 359900
workers: 2
parallel_runs: 2
cores: 2
command: scripts/isolated build/bin/taugait experiment run paper-tau-zero --runs 12 --generations 100 --population 100 --seed 1 --out docs/results/paper-tau-zero/study
