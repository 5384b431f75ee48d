requests: 10000
redispatched: 0
backup_copies: 0
duplicate_results: 0
stale_results: 0
results_for_other_runs: 9980
implausible_results: 0
workers_lost: 0
mismatched_workers: 0
unreachable_workers: 0
best_results_rescored: 100
rescored_contradicted: 0
evaluating_from_unix: 1798164613.6365738
evaluating_until_unix: 1798165379.8582454
evaluating_seconds: 749.72854722400007
workers:
  - id: study-1691-0
    host: vm
    joined_after_seconds: 0.50510160299999995
    results: 4990
    late_copies: 0
    busy_seconds: 373.02282807799918
    wasted_seconds: 0
  - id: study-1691-1
    host: vm
    joined_after_seconds: 0.41950359799999998
    results: 5010
    late_copies: 0
    busy_seconds: 373.22782591900034
    wasted_seconds: 0
