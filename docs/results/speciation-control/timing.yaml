wall_seconds: 5730.8702492689999
evaluations: 200000
workers: 2
parallel_runs: 2
cores: 2
command: scripts/isolated build/bin/taugait experiment run speciation-control --runs 10 --generations 100 --population 100 --seed 1 --out ../studies/speciation-control
