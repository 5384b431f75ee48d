requests: 10000
redispatched: 0
backup_copies: 0
duplicate_results: 0
stale_results: 0
results_for_other_runs: 9909
implausible_results: 0
workers_lost: 0
mismatched_workers: 0
unreachable_workers: 0
best_results_rescored: 100
rescored_contradicted: 0
evaluating_from_unix: 1798170736.4364431
evaluating_until_unix: 1798171430.167908
evaluating_seconds: 680.34888439899999
workers:
  - id: study-26827-0
    host: vm
    joined_after_seconds: 0.41388218199999999
    results: 5020
    late_copies: 0
    busy_seconds: 347.51580731300044
    wasted_seconds: 0
  - id: study-26827-1
    host: vm
    joined_after_seconds: 0.38819133300000003
    results: 4980
    late_copies: 0
    busy_seconds: 350.23958493699956
    wasted_seconds: 0
