requests: 5524
redispatched: 28
backup_copies: 0
duplicate_results: 24
stale_results: 0
results_for_other_runs: 5521
implausible_results: 0
workers_lost: 14
mismatched_workers: 0
unreachable_workers: 0
best_results_rescored: 55
rescored_contradicted: 0
evaluating_from_unix: 1798143321.6432536
evaluating_until_unix: 1798143929.2834275
evaluating_seconds: 595.56816325500017
workers:
  - id: study-7957-0
    host: vm
    joined_after_seconds: 0.18323920399999999
    results: 2745
    late_copies: 14
    busy_seconds: 308.04250834699991
    wasted_seconds: 4.083106152
  - id: study-7957-1
    host: vm
    joined_after_seconds: 0.197831697
    results: 2755
    late_copies: 10
    busy_seconds: 283.38539127500007
    wasted_seconds: 3.5752039680000007
