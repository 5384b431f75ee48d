requests: 10000
redispatched: 0
backup_copies: 0
duplicate_results: 0
stale_results: 0
results_for_other_runs: 9956
implausible_results: 0
workers_lost: 0
mismatched_workers: 0
unreachable_workers: 0
best_results_rescored: 100
rescored_contradicted: 0
evaluating_from_unix: 1798149994.5644984
evaluating_until_unix: 1798150740.9533141
evaluating_seconds: 730.6842971420001
workers:
  - id: study-28290-0
    host: vm
    joined_after_seconds: 0.186774317
    results: 4994
    late_copies: 0
    busy_seconds: 367.6366467549999
    wasted_seconds: 0
  - id: study-28290-1
    host: vm
    joined_after_seconds: 0.36738107399999997
    results: 5006
    late_copies: 0
    busy_seconds: 368.00698485199985
    wasted_seconds: 0
