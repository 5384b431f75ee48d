requests: 2700
redispatched: 0
backup_copies: 0
duplicate_results: 0
stale_results: 0
results_for_other_runs: 2672
implausible_results: 0
workers_lost: 0
mismatched_workers: 0
unreachable_workers: 0
best_results_rescored: 27
rescored_contradicted: 0
evaluating_from_unix: 1798170480.9492388
evaluating_until_unix: 1798170689.6055989
evaluating_seconds: 204.95699605199994
workers:
  - id: study-26827-0
    host: vm
    joined_after_seconds: 0.16554343499999999
    results: 1354
    late_copies: 0
    busy_seconds: 100.01599720000006
    wasted_seconds: 0
  - id: study-26827-1
    host: vm
    joined_after_seconds: 0.17761334600000001
    results: 1346
    late_copies: 0
    busy_seconds: 101.31915109600001
    wasted_seconds: 0
