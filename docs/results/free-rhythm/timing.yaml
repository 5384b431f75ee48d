wall_seconds: 9451.4690633779992
evaluations: 199900
workers: 2
parallel_runs: 2
cores: 2
command: scripts/isolated build/bin/taugait experiment run free-rhythm --runs 10 --generations 100 --population 100 --seed 1 --out ../studies/free-rhythm
