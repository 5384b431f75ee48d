wall_seconds: 7769.5929989429997
evaluations: 200000
workers: 2
parallel_runs: 2
cores: 2
command: scripts/isolated build/bin/taugait experiment run free-rhythm-tau-zero --runs 10 --generations 100 --population 100 --seed 1 --out ../studies/free-rhythm-tau-zero
