requests: 10003
redispatched: 6
backup_copies: 0
duplicate_results: 3
stale_results: 0
results_for_other_runs: 8995
implausible_results: 0
workers_lost: 3
mismatched_workers: 0
unreachable_workers: 0
best_results_rescored: 100
rescored_contradicted: 0
evaluating_from_unix: 1798133608.4534297
evaluating_until_unix: 1798134014.4320314
evaluating_seconds: 388.84199903600006
workers:
  - id: study-20633-0
    host: vm
    joined_after_seconds: 0.62382863200000005
    results: 5079
    late_copies: 1
    busy_seconds: 148.6790570790003
    wasted_seconds: 0.091995246000000003
  - id: study-20633-1
    host: vm
    joined_after_seconds: 0.62074827399999999
    results: 4921
    late_copies: 2
    busy_seconds: 146.96418529200002
    wasted_seconds: 0.35659817500000002
