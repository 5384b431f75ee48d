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
evaluating_from_unix: 1798170692.3493896
evaluating_until_unix: 1798171394.1920302
evaluating_seconds: 687.3741291609997
workers:
  - id: study-26827-0
    host: vm
    joined_after_seconds: 0.010419207
    results: 5019
    late_copies: 0
    busy_seconds: 347.09016384600034
    wasted_seconds: 0
  - id: study-26827-1
    host: vm
    joined_after_seconds: 0.0086409590000000001
    results: 4981
    late_copies: 0
    busy_seconds: 343.08747824599914
    wasted_seconds: 0
