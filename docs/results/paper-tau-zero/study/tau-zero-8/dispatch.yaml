requests: 9412
redispatched: 14
backup_copies: 0
duplicate_results: 12
stale_results: 0
results_for_other_runs: 9389
implausible_results: 0
workers_lost: 7
mismatched_workers: 0
unreachable_workers: 0
best_results_rescored: 94
rescored_contradicted: 0
evaluating_from_unix: 1798163814.2361166
evaluating_until_unix: 1798164654.1471572
evaluating_seconds: 823.62843476800049
workers:
  - id: study-1691-0
    host: vm
    joined_after_seconds: 0.19096653499999999
    results: 4669
    late_copies: 6
    busy_seconds: 424.39581498900037
    wasted_seconds: 1.14915539
  - id: study-1691-1
    host: vm
    joined_after_seconds: 0.19761532100000001
    results: 4731
    late_copies: 6
    busy_seconds: 422.6924125569999
    wasted_seconds: 0.94949877500000013
