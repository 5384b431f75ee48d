requests: 10135
redispatched: 162
backup_copies: 0
duplicate_results: 127
stale_results: 8
results_for_other_runs: 10199
implausible_results: 0
workers_lost: 81
mismatched_workers: 0
unreachable_workers: 0
best_results_rescored: 100
rescored_contradicted: 0
evaluating_from_unix: 1798158272.1650722
evaluating_until_unix: 1798159767.4005685
evaluating_seconds: 1473.1486115860002
workers:
  - id: study-7822-0
    host: vm
    joined_after_seconds: 0.78919172299999996
    results: 4974
    late_copies: 62
    busy_seconds: 752.49829708699951
    wasted_seconds: 31.744217455000008
  - id: study-7822-1
    host: vm
    joined_after_seconds: 0.74537370000000003
    results: 5026
    late_copies: 65
    busy_seconds: 765.01047237500211
    wasted_seconds: 48.273903426999993
