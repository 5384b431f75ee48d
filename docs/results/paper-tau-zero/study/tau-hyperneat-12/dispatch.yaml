requests: 10000
redispatched: 0
backup_copies: 0
duplicate_results: 0
stale_results: 0
results_for_other_runs: 9980
implausible_results: 0
workers_lost: 0
mismatched_workers: 0
unreachable_workers: 0
best_results_rescored: 100
rescored_contradicted: 0
evaluating_from_unix: 1798173637.5362918
evaluating_until_unix: 1798174383.6761928
evaluating_seconds: 730.64190179500008
workers:
  - id: study-26827-0
    host: vm
    joined_after_seconds: 0.93328692599999996
    results: 4993
    late_copies: 0
    busy_seconds: 365.07589617300039
    wasted_seconds: 0
  - id: study-26827-1
    host: vm
    joined_after_seconds: 0.89000255699999997
    results: 5007
    late_copies: 0
    busy_seconds: 362.56355507700101
    wasted_seconds: 0
