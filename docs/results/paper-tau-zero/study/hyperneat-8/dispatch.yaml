requests: 10000
redispatched: 0
backup_copies: 0
duplicate_results: 0
stale_results: 0
results_for_other_runs: 9975
implausible_results: 0
workers_lost: 0
mismatched_workers: 0
unreachable_workers: 0
best_results_rescored: 100
rescored_contradicted: 0
evaluating_from_unix: 1798164656.4201212
evaluating_until_unix: 1798165417.510303
evaluating_seconds: 745.78462569600003
workers:
  - id: study-1691-0
    host: vm
    joined_after_seconds: 0.103416102
    results: 4990
    late_copies: 0
    busy_seconds: 384.57456381500072
    wasted_seconds: 0
  - id: study-1691-1
    host: vm
    joined_after_seconds: 0.095789128000000001
    results: 5010
    late_copies: 0
    busy_seconds: 384.2210968219984
    wasted_seconds: 0
