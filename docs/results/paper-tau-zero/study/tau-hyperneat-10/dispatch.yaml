requests: 10000
redispatched: 0
backup_copies: 0
duplicate_results: 0
stale_results: 0
results_for_other_runs: 9910
implausible_results: 0
workers_lost: 0
mismatched_workers: 0
unreachable_workers: 0
best_results_rescored: 100
rescored_contradicted: 0
evaluating_from_unix: 1798171396.4119358
evaluating_until_unix: 1798172113.6864696
evaluating_seconds: 702.90776782299974
workers:
  - id: study-26827-0
    host: vm
    joined_after_seconds: 0.56959916600000005
    results: 4981
    late_copies: 0
    busy_seconds: 366.83712764400013
    wasted_seconds: 0
  - id: study-26827-1
    host: vm
    joined_after_seconds: 0.61686767200000003
    results: 5019
    late_copies: 0
    busy_seconds: 368.55475246200064
    wasted_seconds: 0
