requests: 10145
redispatched: 161
backup_copies: 0
duplicate_results: 132
stale_results: 13
results_for_other_runs: 10044
implausible_results: 0
workers_lost: 82
mismatched_workers: 0
unreachable_workers: 0
best_results_rescored: 100
rescored_contradicted: 0
evaluating_from_unix: 1798158231.099021
evaluating_until_unix: 1798159724.800571
evaluating_seconds: 1469.4776234400001
workers:
  - id: study-7822-0
    host: vm
    joined_after_seconds: 0.385491637
    results: 4969
    late_copies: 74
    busy_seconds: 728.5961204619997
    wasted_seconds: 55.966760190000009
  - id: study-7822-1
    host: vm
    joined_after_seconds: 0.446572042
    results: 5031
    late_copies: 58
    busy_seconds: 711.93904494900198
    wasted_seconds: 50.073153923000007
