requests: 10042
redispatched: 57
backup_copies: 0
duplicate_results: 40
stale_results: 2
results_for_other_runs: 0
implausible_results: 0
workers_lost: 29
mismatched_workers: 0
unreachable_workers: 0
best_results_rescored: 100
rescored_contradicted: 0
evaluating_from_unix: 1798210201.1408291
evaluating_until_unix: 1798211062.8397326
evaluating_seconds: 841.25504434799984
workers:
  - id: worker-26301-0
    host: vm
    joined_after_seconds: 0.43105553400000002
    results: 4965
    late_copies: 20
    busy_seconds: 827.24158885399925
    wasted_seconds: 46.107696745999995
  - id: worker-26301-1
    host: vm
    joined_after_seconds: 0.49098255899999999
    results: 5035
    late_copies: 20
    busy_seconds: 825.09258171299621
    wasted_seconds: 34.146448859000003
