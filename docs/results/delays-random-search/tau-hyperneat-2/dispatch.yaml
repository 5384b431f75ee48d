requests: 10019
redispatched: 26
backup_copies: 0
duplicate_results: 19
stale_results: 0
results_for_other_runs: 10867
implausible_results: 0
workers_lost: 13
mismatched_workers: 0
unreachable_workers: 0
best_results_rescored: 100
rescored_contradicted: 0
evaluating_from_unix: 1798133518.7853305
evaluating_until_unix: 1798134027.2431469
evaluating_seconds: 487.38889618899992
workers:
  - id: study-20633-0
    host: vm
    joined_after_seconds: 0.238159437
    results: 4995
    late_copies: 8
    busy_seconds: 296.50453262200057
    wasted_seconds: 4.970386722999999
  - id: study-20633-1
    host: vm
    joined_after_seconds: 0.44603302299999997
    results: 5005
    late_copies: 11
    busy_seconds: 298.03498553499941
    wasted_seconds: 4.0170939520000006
