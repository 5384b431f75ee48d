requests: 10472
redispatched: 530
backup_copies: 0
duplicate_results: 455
stale_results: 13
results_for_other_runs: 9520
implausible_results: 0
workers_lost: 269
mismatched_workers: 0
unreachable_workers: 0
best_results_rescored: 100
rescored_contradicted: 0
evaluating_from_unix: 1798132078.315316
evaluating_until_unix: 1798133506.2437203
evaluating_seconds: 1401.753454681
workers:
  - id: study-20633-0
    host: vm
    joined_after_seconds: 0.214912503
    results: 4900
    late_copies: 235
    busy_seconds: 452.858455856001
    wasted_seconds: 142.19083658399995
  - id: study-20633-1
    host: vm
    joined_after_seconds: 0.245977635
    results: 5100
    late_copies: 220
    busy_seconds: 452.91505272200038
    wasted_seconds: 162.91447063100006
