requests: 10000
redispatched: 0
backup_copies: 0
duplicate_results: 0
stale_results: 0
results_for_other_runs: 9887
implausible_results: 0
workers_lost: 0
mismatched_workers: 0
unreachable_workers: 0
best_results_rescored: 100
rescored_contradicted: 0
evaluating_from_unix: 1798150743.2714615
evaluating_until_unix: 1798151470.6491289
evaluating_seconds: 711.84840425699997
workers:
  - id: study-28290-0
    host: vm
    joined_after_seconds: 0.22039191399999999
    results: 4998
    late_copies: 0
    busy_seconds: 347.34429275199994
    wasted_seconds: 0
  - id: study-28290-1
    host: vm
    joined_after_seconds: 0.375648908
    results: 5002
    late_copies: 0
    busy_seconds: 347.83983449300081
    wasted_seconds: 0
