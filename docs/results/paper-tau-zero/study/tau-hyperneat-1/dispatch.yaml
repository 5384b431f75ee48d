requests: 10000
redispatched: 0
backup_copies: 0
duplicate_results: 0
stale_results: 0
results_for_other_runs: 10000
implausible_results: 0
workers_lost: 0
mismatched_workers: 0
unreachable_workers: 0
best_results_rescored: 100
rescored_contradicted: 0
evaluating_from_unix: 1798140007.0414736
evaluating_until_unix: 1798140797.4594827
evaluating_seconds: 772.88968003800028
workers:
  - id: study-22284-0
    host: vm
    joined_after_seconds: 0.25372564199999997
    results: 4983
    late_copies: 0
    busy_seconds: 402.88959243900109
    wasted_seconds: 0
  - id: study-22284-1
    host: vm
    joined_after_seconds: 0.23404436000000001
    results: 5017
    late_copies: 0
    busy_seconds: 400.81964786999913
    wasted_seconds: 0
