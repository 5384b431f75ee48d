requests: 10000
redispatched: 0
backup_copies: 0
duplicate_results: 0
stale_results: 0
results_for_other_runs: 10096
implausible_results: 0
workers_lost: 0
mismatched_workers: 0
unreachable_workers: 0
best_results_rescored: 100
rescored_contradicted: 0
evaluating_from_unix: 1798134777.2968431
evaluating_until_unix: 1798135032.1285648
evaluating_seconds: 242.26066332900004
workers:
  - id: study-20633-0
    host: vm
    joined_after_seconds: 0.73113942700000001
    results: 4970
    late_copies: 0
    busy_seconds: 159.24091846600021
    wasted_seconds: 0
  - id: study-20633-1
    host: vm
    joined_after_seconds: 0.88977586900000005
    results: 5030
    late_copies: 0
    busy_seconds: 161.56823737200011
    wasted_seconds: 0
