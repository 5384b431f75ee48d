requests: 10000
redispatched: 0
backup_copies: 0
duplicate_results: 0
stale_results: 0
results_for_other_runs: 10620
implausible_results: 0
workers_lost: 0
mismatched_workers: 0
unreachable_workers: 0
best_results_rescored: 100
rescored_contradicted: 0
evaluating_from_unix: 1798134516.3860331
evaluating_until_unix: 1798134779.6994066
evaluating_seconds: 249.99124490699998
workers:
  - id: study-20633-0
    host: vm
    joined_after_seconds: 0.16534094299999999
    results: 4984
    late_copies: 0
    busy_seconds: 158.15154207100025
    wasted_seconds: 0
  - id: study-20633-1
    host: vm
    joined_after_seconds: 0.61172026400000001
    results: 5016
    late_copies: 0
    busy_seconds: 161.7115274439999
    wasted_seconds: 0
