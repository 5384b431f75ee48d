requests: 10073
redispatched: 87
backup_copies: 0
duplicate_results: 68
stale_results: 5
results_for_other_runs: 9258
implausible_results: 0
workers_lost: 45
mismatched_workers: 0
unreachable_workers: 0
best_results_rescored: 100
rescored_contradicted: 0
evaluating_from_unix: 1798134029.9556713
evaluating_until_unix: 1798134514.3675539
evaluating_seconds: 465.67640594300002
workers:
  - id: study-20633-0
    host: vm
    joined_after_seconds: 0.33699284800000001
    results: 5089
    late_copies: 36
    busy_seconds: 159.18796847399952
    wasted_seconds: 16.046237787000003
  - id: study-20633-1
    host: vm
    joined_after_seconds: 0.34003714899999998
    results: 4911
    late_copies: 32
    busy_seconds: 180.77182009399937
    wasted_seconds: 14.006038811
