requests: 9200
redispatched: 0
backup_copies: 0
duplicate_results: 0
stale_results: 0
results_for_other_runs: 9200
implausible_results: 0
workers_lost: 0
mismatched_workers: 0
unreachable_workers: 0
best_results_rescored: 92
rescored_contradicted: 0
evaluating_from_unix: 1798152085.1929269
evaluating_until_unix: 1798152764.4377482
evaluating_seconds: 664.50157649299979
workers:
  - id: study-11826-0
    host: vm
    joined_after_seconds: 0.25839308799999999
    results: 4604
    late_copies: 0
    busy_seconds: 323.01285822400024
    wasted_seconds: 0
  - id: study-11826-1
    host: vm
    joined_after_seconds: 0.26230044000000002
    results: 4596
    late_copies: 0
    busy_seconds: 326.56866086499844
    wasted_seconds: 0
