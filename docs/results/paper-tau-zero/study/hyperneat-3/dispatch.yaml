requests: 10000
redispatched: 0
backup_copies: 0
duplicate_results: 0
stale_results: 0
results_for_other_runs: 9928
implausible_results: 0
workers_lost: 0
mismatched_workers: 0
unreachable_workers: 0
best_results_rescored: 100
rescored_contradicted: 0
evaluating_from_unix: 1798149273.8489153
evaluating_until_unix: 1798149992.3380291
evaluating_seconds: 701.64216609399989
workers:
  - id: study-28290-0
    host: vm
    joined_after_seconds: 0.158260186
    results: 4994
    late_copies: 0
    busy_seconds: 364.38938879300082
    wasted_seconds: 0
  - id: study-28290-1
    host: vm
    joined_after_seconds: 0.302332979
    results: 5006
    late_copies: 0
    busy_seconds: 367.21315329300063
    wasted_seconds: 0
