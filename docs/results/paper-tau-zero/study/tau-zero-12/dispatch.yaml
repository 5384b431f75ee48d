requests: 10000
redispatched: 0
backup_copies: 0
duplicate_results: 0
stale_results: 0
results_for_other_runs: 9986
implausible_results: 0
workers_lost: 0
mismatched_workers: 0
unreachable_workers: 0
best_results_rescored: 100
rescored_contradicted: 0
evaluating_from_unix: 1798172939.4294567
evaluating_until_unix: 1798173684.1022372
evaluating_seconds: 728.59214775899977
workers:
  - id: study-26827-0
    host: vm
    joined_after_seconds: 0.51473194899999997
    results: 4983
    late_copies: 0
    busy_seconds: 379.49039240499945
    wasted_seconds: 0
  - id: study-26827-1
    host: vm
    joined_after_seconds: 0.61353225600000005
    results: 5017
    late_copies: 0
    busy_seconds: 381.90432547700073
    wasted_seconds: 0
