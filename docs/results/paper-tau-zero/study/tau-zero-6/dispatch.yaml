requests: 9700
redispatched: 0
backup_copies: 0
duplicate_results: 0
stale_results: 0
results_for_other_runs: 9683
implausible_results: 0
workers_lost: 0
mismatched_workers: 0
unreachable_workers: 0
best_results_rescored: 97
rescored_contradicted: 0
evaluating_from_unix: 1798152085.2450733
evaluating_until_unix: 1798152792.540076
evaluating_seconds: 692.66224510500012
workers:
  - id: study-11826-0
    host: vm
    joined_after_seconds: 0.206193341
    results: 4833
    late_copies: 0
    busy_seconds: 369.93222800300146
    wasted_seconds: 0
  - id: study-11826-1
    host: vm
    joined_after_seconds: 0.21035026700000001
    results: 4867
    late_copies: 0
    busy_seconds: 366.75993624799918
    wasted_seconds: 0
