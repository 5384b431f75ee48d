requests: 3930
redispatched: 456
backup_copies: 0
duplicate_results: 409
stale_results: 21
results_for_other_runs: 3951
implausible_results: 0
workers_lost: 229
mismatched_workers: 0
unreachable_workers: 0
best_results_rescored: 35
rescored_contradicted: 0
evaluating_from_unix: 1798157197.8658872
evaluating_until_unix: 1798158228.6393244
evaluating_seconds: 1025.723860457
workers:
  - id: study-7822-0
    host: vm
    joined_after_seconds: 0.17137516
    results: 1732
    late_copies: 211
    busy_seconds: 559.44164622099879
    wasted_seconds: 328.6066716969998
  - id: study-7822-1
    host: vm
    joined_after_seconds: 0.16902418499999999
    results: 1768
    late_copies: 198
    busy_seconds: 551.30806202799965
    wasted_seconds: 293.468164457
