requests: 10000
redispatched: 0
backup_copies: 0
duplicate_results: 0
stale_results: 0
results_for_other_runs: 9167
implausible_results: 0
workers_lost: 0
mismatched_workers: 0
unreachable_workers: 0
best_results_rescored: 100
rescored_contradicted: 0
evaluating_from_unix: 1798134781.3956673
evaluating_until_unix: 1798135018.8253663
evaluating_seconds: 227.04569849000001
workers:
  - id: study-20633-0
    host: vm
    joined_after_seconds: 0.29813352100000001
    results: 4967
    late_copies: 0
    busy_seconds: 83.110685593000213
    wasted_seconds: 0
  - id: study-20633-1
    host: vm
    joined_after_seconds: 0.59371435699999997
    results: 5033
    late_copies: 0
    busy_seconds: 83.092701936000296
    wasted_seconds: 0
