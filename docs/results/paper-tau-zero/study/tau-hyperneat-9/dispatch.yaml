requests: 3400
redispatched: 0
backup_copies: 0
duplicate_results: 0
stale_results: 0
results_for_other_runs: 3390
implausible_results: 0
workers_lost: 0
mismatched_workers: 0
unreachable_workers: 0
best_results_rescored: 34
rescored_contradicted: 0
evaluating_from_unix: 1798170480.9592001
evaluating_until_unix: 1798170734.4103198
evaluating_seconds: 248.63089902699997
workers:
  - id: study-26827-0
    host: vm
    joined_after_seconds: 0.15551695400000001
    results: 1703
    late_copies: 0
    busy_seconds: 134.66273495299998
    wasted_seconds: 0
  - id: study-26827-1
    host: vm
    joined_after_seconds: 0.16788593399999999
    results: 1697
    late_copies: 0
    busy_seconds: 133.71568500300009
    wasted_seconds: 0
