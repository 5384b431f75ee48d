requests: 4433
redispatched: 458
backup_copies: 0
duplicate_results: 429
stale_results: 4
results_for_other_runs: 4345
implausible_results: 0
workers_lost: 229
mismatched_workers: 0
unreachable_workers: 0
best_results_rescored: 40
rescored_contradicted: 0
evaluating_from_unix: 1798157197.8459029
evaluating_until_unix: 1798158267.7947214
evaluating_seconds: 1062.2415008380001
workers:
  - id: study-7822-0
    host: vm
    joined_after_seconds: 0.19129737299999999
    results: 1974
    late_copies: 218
    busy_seconds: 472.50308913200115
    wasted_seconds: 266.52907653500017
  - id: study-7822-1
    host: vm
    joined_after_seconds: 0.18918707500000001
    results: 2026
    late_copies: 211
    busy_seconds: 479.04115191000091
    wasted_seconds: 251.498298901
