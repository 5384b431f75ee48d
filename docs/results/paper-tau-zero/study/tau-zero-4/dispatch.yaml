requests: 10000
redispatched: 0
backup_copies: 0
duplicate_results: 0
stale_results: 0
results_for_other_runs: 9958
implausible_results: 0
workers_lost: 0
mismatched_workers: 0
unreachable_workers: 0
best_results_rescored: 100
rescored_contradicted: 0
evaluating_from_unix: 1798149295.2194958
evaluating_until_unix: 1798150015.8026228
evaluating_seconds: 704.03021762500009
workers:
  - id: study-28290-0
    host: vm
    joined_after_seconds: 0.30002185300000001
    results: 4986
    late_copies: 0
    busy_seconds: 352.57683755199992
    wasted_seconds: 0
  - id: study-28290-1
    host: vm
    joined_after_seconds: 0.44509337399999999
    results: 5014
    late_copies: 0
    busy_seconds: 349.9894488850004
    wasted_seconds: 0
