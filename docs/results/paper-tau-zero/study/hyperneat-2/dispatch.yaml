requests: 5823
redispatched: 28
backup_copies: 0
duplicate_results: 23
stale_results: 0
results_for_other_runs: 5824
implausible_results: 0
workers_lost: 14
mismatched_workers: 0
unreachable_workers: 0
best_results_rescored: 58
rescored_contradicted: 0
evaluating_from_unix: 1798143321.6028864
evaluating_until_unix: 1798143960.3650775
evaluating_seconds: 628.90392980799993
workers:
  - id: study-7957-0
    host: vm
    joined_after_seconds: 0.22360971499999999
    results: 2905
    late_copies: 13
    busy_seconds: 316.32357741800007
    wasted_seconds: 3.4745341929999998
  - id: study-7957-1
    host: vm
    joined_after_seconds: 0.23816944600000001
    results: 2895
    late_copies: 10
    busy_seconds: 341.683787381
    wasted_seconds: 2.5768980450000005
