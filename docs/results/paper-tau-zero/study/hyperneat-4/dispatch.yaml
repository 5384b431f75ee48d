requests: 10000
redispatched: 0
backup_copies: 0
duplicate_results: 0
stale_results: 0
results_for_other_runs: 9916
implausible_results: 0
workers_lost: 0
mismatched_workers: 0
unreachable_workers: 0
best_results_rescored: 100
rescored_contradicted: 0
evaluating_from_unix: 1798150017.792295
evaluating_until_unix: 1798150764.0041928
evaluating_seconds: 730.70980644500003
workers:
  - id: study-28290-0
    host: vm
    joined_after_seconds: 0.44916481899999999
    results: 4967
    late_copies: 0
    busy_seconds: 375.13608411700108
    wasted_seconds: 0
  - id: study-28290-1
    host: vm
    joined_after_seconds: 0.131330689
    results: 5033
    late_copies: 0
    busy_seconds: 375.43584985099909
    wasted_seconds: 0
