requests: 10067
redispatched: 85
backup_copies: 0
duplicate_results: 65
stale_results: 2
results_for_other_runs: 10548
implausible_results: 0
workers_lost: 43
mismatched_workers: 0
unreachable_workers: 0
best_results_rescored: 100
rescored_contradicted: 0
evaluating_from_unix: 1798134017.2434361
evaluating_until_unix: 1798134532.581933
evaluating_seconds: 490.62059986699984
workers:
  - id: study-20633-0
    host: vm
    joined_after_seconds: 6.6120482760000003
    results: 5025
    late_copies: 33
    busy_seconds: 311.88534717599964
    wasted_seconds: 25.515402293000005
  - id: study-20633-1
    host: vm
    joined_after_seconds: 6.6122069479999999
    results: 4975
    late_copies: 32
    busy_seconds: 293.01249192200095
    wasted_seconds: 12.343333393999998
