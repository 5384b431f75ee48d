requests: 10000
redispatched: 0
backup_copies: 0
duplicate_results: 0
stale_results: 0
results_for_other_runs: 9941
implausible_results: 0
workers_lost: 0
mismatched_workers: 0
unreachable_workers: 0
best_results_rescored: 100
rescored_contradicted: 0
evaluating_from_unix: 1798172115.8159316
evaluating_until_unix: 1798172892.6677613
evaluating_seconds: 760.50861777399984
workers:
  - id: study-26827-0
    host: vm
    joined_after_seconds: 0.46237314800000001
    results: 4989
    late_copies: 0
    busy_seconds: 390.20579217500017
    wasted_seconds: 0
  - id: study-26827-1
    host: vm
    joined_after_seconds: 0.462401642
    results: 5011
    late_copies: 0
    busy_seconds: 385.41067093200013
    wasted_seconds: 0
