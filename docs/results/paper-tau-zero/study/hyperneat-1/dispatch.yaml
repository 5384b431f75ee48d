requests: 10000
redispatched: 0
backup_copies: 0
duplicate_results: 0
stale_results: 0
results_for_other_runs: 9785
implausible_results: 0
workers_lost: 0
mismatched_workers: 0
unreachable_workers: 0
best_results_rescored: 100
rescored_contradicted: 0
evaluating_from_unix: 1798140797.4328549
evaluating_until_unix: 1798141732.5695868
evaluating_seconds: 917.639467975
workers:
  - id: study-22284-0
    host: vm
    joined_after_seconds: 0.32466907
    results: 4939
    late_copies: 0
    busy_seconds: 475.4109613069989
    wasted_seconds: 0
  - id: study-22284-1
    host: vm
    joined_after_seconds: 0.21253291799999999
    results: 5061
    late_copies: 0
    busy_seconds: 477.17631828700075
    wasted_seconds: 0
