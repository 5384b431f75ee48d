requests: 10000
redispatched: 0
backup_copies: 0
duplicate_results: 0
stale_results: 0
results_for_other_runs: 9186
implausible_results: 0
workers_lost: 0
mismatched_workers: 0
unreachable_workers: 0
best_results_rescored: 100
rescored_contradicted: 0
evaluating_from_unix: 1798173686.4402564
evaluating_until_unix: 1798174411.6799855
evaluating_seconds: 710.72137315200007
workers:
  - id: study-26827-0
    host: vm
    joined_after_seconds: 0.34413315500000002
    results: 4991
    late_copies: 0
    busy_seconds: 372.49658939100044
    wasted_seconds: 0
  - id: study-26827-1
    host: vm
    joined_after_seconds: 0.34409367000000002
    results: 5009
    late_copies: 0
    busy_seconds: 375.36659120299987
    wasted_seconds: 0
