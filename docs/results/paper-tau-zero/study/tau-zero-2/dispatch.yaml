requests: 10000
redispatched: 0
backup_copies: 0
duplicate_results: 0
stale_results: 0
results_for_other_runs: 9985
implausible_results: 0
workers_lost: 0
mismatched_workers: 0
unreachable_workers: 0
best_results_rescored: 100
rescored_contradicted: 0
evaluating_from_unix: 1798140799.1124878
evaluating_until_unix: 1798141743.3350601
evaluating_seconds: 925.06448597999997
workers:
  - id: study-22284-0
    host: vm
    joined_after_seconds: 0.64528939900000004
    results: 4989
    late_copies: 0
    busy_seconds: 460.01617819400184
    wasted_seconds: 0
  - id: study-22284-1
    host: vm
    joined_after_seconds: 0.556227001
    results: 5011
    late_copies: 0
    busy_seconds: 458.08390356499814
    wasted_seconds: 0
