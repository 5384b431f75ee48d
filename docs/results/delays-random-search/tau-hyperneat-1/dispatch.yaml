requests: 10441
redispatched: 534
backup_copies: 0
duplicate_results: 426
stale_results: 15
results_for_other_runs: 11285
implausible_results: 0
workers_lost: 272
mismatched_workers: 0
unreachable_workers: 0
best_results_rescored: 100
rescored_contradicted: 0
evaluating_from_unix: 1798132078.3046205
evaluating_until_unix: 1798133605.0873599
evaluating_seconds: 1478.9365267100004
workers:
  - id: study-20633-0
    host: vm
    joined_after_seconds: 0.22589480000000001
    results: 4971
    late_copies: 217
    busy_seconds: 931.59730445499838
    wasted_seconds: 331.05937398499975
  - id: study-20633-1
    host: vm
    joined_after_seconds: 0.25689345699999999
    results: 5029
    late_copies: 209
    busy_seconds: 935.88055394699802
    wasted_seconds: 318.28014833199978
