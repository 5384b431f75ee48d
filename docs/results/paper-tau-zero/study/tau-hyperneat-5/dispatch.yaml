requests: 10000
redispatched: 0
backup_copies: 0
duplicate_results: 0
stale_results: 0
results_for_other_runs: 10034
implausible_results: 0
workers_lost: 0
mismatched_workers: 0
unreachable_workers: 0
best_results_rescored: 100
rescored_contradicted: 0
evaluating_from_unix: 1798150765.9939451
evaluating_until_unix: 1798151499.1545033
evaluating_seconds: 718.49656631999972
workers:
  - id: study-28290-0
    host: vm
    joined_after_seconds: 0.66233576000000005
    results: 5025
    late_copies: 0
    busy_seconds: 378.87882254800064
    wasted_seconds: 0
  - id: study-28290-1
    host: vm
    joined_after_seconds: 0.52474812100000001
    results: 4975
    late_copies: 0
    busy_seconds: 377.50622448000001
    wasted_seconds: 0
