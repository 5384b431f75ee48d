wall_seconds: 6789.1382407390001
evaluations: 200000
workers: 2
parallel_runs: 2
cores: 2
command: scripts/isolated build/bin/taugait experiment run uncapped --runs 10 --generations 100 --population 100 --seed 1 --out ../studies/uncapped
