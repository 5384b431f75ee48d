requests: 10000
redispatched: 0
backup_copies: 0
duplicate_results: 0
stale_results: 0
results_for_other_runs: 9983
implausible_results: 0
workers_lost: 0
mismatched_workers: 0
unreachable_workers: 0
best_results_rescored: 100
rescored_contradicted: 0
evaluating_from_unix: 1798171432.5556107
evaluating_until_unix: 1798172154.2028775
evaluating_seconds: 706.44586025199965
workers:
  - id: study-26827-0
    host: vm
    joined_after_seconds: 0.51462359499999999
    results: 4990
    late_copies: 0
    busy_seconds: 345.90615306700101
    wasted_seconds: 0
  - id: study-26827-1
    host: vm
    joined_after_seconds: 0.51476598500000004
    results: 5010
    late_copies: 0
    busy_seconds: 345.24697822899907
    wasted_seconds: 0
