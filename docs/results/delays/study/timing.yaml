wall_seconds: 23233.505854194002
evaluations: 386500
workers: 2
parallel_runs: 2
cores: 2
command: scripts/isolated build/bin/taugait experiment run delays --runs 12 --generations 100 --population 100 --seed 1 --out docs/results/delays/study
