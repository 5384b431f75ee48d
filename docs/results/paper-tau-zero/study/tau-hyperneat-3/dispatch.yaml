requests: 4602
redispatched: 4
backup_copies: 0
duplicate_results: 2
stale_results: 0
results_for_other_runs: 4586
implausible_results: 0
workers_lost: 2
mismatched_workers: 0
unreachable_workers: 0
best_results_rescored: 46
rescored_contradicted: 0
evaluating_from_unix: 1798148838.9085374
evaluating_until_unix: 1798149293.2191312
evaluating_seconds: 445.89689176599995
workers:
  - id: study-28290-0
    host: vm
    joined_after_seconds: 0.20825932
    results: 2301
    late_copies: 0
    busy_seconds: 230.34624677100052
    wasted_seconds: 0
  - id: study-28290-1
    host: vm
    joined_after_seconds: 0.12588085299999999
    results: 2299
    late_copies: 2
    busy_seconds: 231.95060066299922
    wasted_seconds: 0.53620310699999996
