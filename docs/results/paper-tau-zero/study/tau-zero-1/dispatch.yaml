requests: 10000
redispatched: 0
backup_copies: 0
duplicate_results: 0
stale_results: 0
results_for_other_runs: 9948
implausible_results: 0
workers_lost: 0
mismatched_workers: 0
unreachable_workers: 0
best_results_rescored: 100
rescored_contradicted: 0
evaluating_from_unix: 1798140007.0418646
evaluating_until_unix: 1798140794.9264698
evaluating_seconds: 770.52678522900032
workers:
  - id: study-22284-0
    host: vm
    joined_after_seconds: 0.24895402699999999
    results: 4978
    late_copies: 0
    busy_seconds: 381.37086704299855
    wasted_seconds: 0
  - id: study-22284-1
    host: vm
    joined_after_seconds: 0.23382900100000001
    results: 5022
    late_copies: 0
    busy_seconds: 383.29127312000026
    wasted_seconds: 0
