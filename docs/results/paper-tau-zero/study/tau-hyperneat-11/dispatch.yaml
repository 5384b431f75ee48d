requests: 10000
redispatched: 0
backup_copies: 0
duplicate_results: 0
stale_results: 0
results_for_other_runs: 9969
implausible_results: 0
workers_lost: 0
mismatched_workers: 0
unreachable_workers: 0
best_results_rescored: 100
rescored_contradicted: 0
evaluating_from_unix: 1798172156.2071583
evaluating_until_unix: 1798172937.3936131
evaluating_seconds: 765.851460223
workers:
  - id: study-26827-0
    host: vm
    joined_after_seconds: 0.53563239200000001
    results: 4982
    late_copies: 0
    busy_seconds: 389.98902003099988
    wasted_seconds: 0
  - id: study-26827-1
    host: vm
    joined_after_seconds: 0.51184357599999997
    results: 5018
    late_copies: 0
    busy_seconds: 395.1092626330003
    wasted_seconds: 0
