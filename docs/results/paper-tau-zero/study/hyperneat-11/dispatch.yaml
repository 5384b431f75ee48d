requests: 10000
redispatched: 0
backup_copies: 0
duplicate_results: 0
stale_results: 0
results_for_other_runs: 9881
implausible_results: 0
workers_lost: 0
mismatched_workers: 0
unreachable_workers: 0
best_results_rescored: 100
rescored_contradicted: 0
evaluating_from_unix: 1798172894.8300617
evaluating_until_unix: 1798173635.314508
evaluating_seconds: 725.02155424600028
workers:
  - id: study-26827-0
    host: vm
    joined_after_seconds: 0.69915265400000004
    results: 4999
    late_copies: 0
    busy_seconds: 359.21835540899974
    wasted_seconds: 0
  - id: study-26827-1
    host: vm
    joined_after_seconds: 0.69869748899999995
    results: 5001
    late_copies: 0
    busy_seconds: 356.05501688599941
    wasted_seconds: 0
