requests: 10000
redispatched: 0
backup_copies: 0
duplicate_results: 0
stale_results: 0
results_for_other_runs: 9298
implausible_results: 0
workers_lost: 0
mismatched_workers: 0
unreachable_workers: 0
best_results_rescored: 100
rescored_contradicted: 0
evaluating_from_unix: 1798134534.533196
evaluating_until_unix: 1798134775.1905065
evaluating_seconds: 230.22568796600009
workers:
  - id: study-20633-0
    host: vm
    joined_after_seconds: 0.110691765
    results: 5047
    late_copies: 0
    busy_seconds: 87.151276683000191
    wasted_seconds: 0
  - id: study-20633-1
    host: vm
    joined_after_seconds: 0.11934301899999999
    results: 4953
    late_copies: 0
    busy_seconds: 83.344940547999826
    wasted_seconds: 0
