requests: 4204
redispatched: 4
backup_copies: 0
duplicate_results: 4
stale_results: 0
results_for_other_runs: 4199
implausible_results: 0
workers_lost: 2
mismatched_workers: 0
unreachable_workers: 0
best_results_rescored: 42
rescored_contradicted: 0
evaluating_from_unix: 1798148838.9137864
evaluating_until_unix: 1798149271.7348511
evaluating_seconds: 425.44566276899997
workers:
  - id: study-28290-0
    host: vm
    joined_after_seconds: 0.10378190299999999
    results: 2088
    late_copies: 2
    busy_seconds: 214.09141770000033
    wasted_seconds: 0.28717214400000002
  - id: study-28290-1
    host: vm
    joined_after_seconds: 0.12040355599999999
    results: 2112
    late_copies: 2
    busy_seconds: 212.15207016599985
    wasted_seconds: 0.33287334299999999
