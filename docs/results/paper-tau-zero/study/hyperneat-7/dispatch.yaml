requests: 8813
redispatched: 16
backup_copies: 0
duplicate_results: 13
stale_results: 0
results_for_other_runs: 8808
implausible_results: 0
workers_lost: 8
mismatched_workers: 0
unreachable_workers: 0
best_results_rescored: 88
rescored_contradicted: 0
evaluating_from_unix: 1798163814.2048957
evaluating_until_unix: 1798164611.4142551
evaluating_seconds: 781.20754770399992
workers:
  - id: study-1691-0
    host: vm
    joined_after_seconds: 0.22192435599999999
    results: 4368
    late_copies: 5
    busy_seconds: 393.1092856789997
    wasted_seconds: 1.1057250940000001
  - id: study-1691-1
    host: vm
    joined_after_seconds: 0.22901331799999999
    results: 4432
    late_copies: 8
    busy_seconds: 394.70243887699991
    wasted_seconds: 1.4781141689999999
