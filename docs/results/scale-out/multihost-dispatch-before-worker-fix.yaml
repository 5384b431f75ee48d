# bench/multihost_dispatch.sh build-release, before workers announced themselves after every trial
# (commit d19a0e9). The reference entry's efficiency is wrong: that version of the script divided
# the 1-worker study's busy time by 32 workers (95.7 % with the right denominator, as in
# multihost-dispatch.yaml). Late copies' time was not recorded apart then.
reference:
  runs: 4
  workers: 32
  evaluations: 8000
  span_seconds: 188.06
  evaluations_per_second: 42.5
  dispatch_efficiency: 0.0299
  all_workers_matched_after_seconds_first_run: 0.26
  all_workers_matched_after_seconds_median: 0.014
  redispatched: 0
  late_copies: 0
  workers_lost: 0
  equal_to_one_worker_study: true
  problems: []
discovery-server:
  runs: 4
  workers: 32
  evaluations: 8000
  span_seconds: 132.863
  evaluations_per_second: 60.2
  dispatch_efficiency: 0.9083
  all_workers_matched_after_seconds_first_run: 3.527
  all_workers_matched_after_seconds_median: 3.511
  redispatched: 1999
  late_copies: 1551
  workers_lost: 1222
  equal_to_one_worker_study: true
  problems: []
lan:
  runs: 4
  workers: 32
  evaluations: 8000
  span_seconds: 154.963
  evaluations_per_second: 51.6
  dispatch_efficiency: 0.9189
  all_workers_matched_after_seconds_first_run: 1.118
  all_workers_matched_after_seconds_median: 2.149
  redispatched: 2224
  late_copies: 1786
  workers_lost: 1628
  equal_to_one_worker_study: true
  problems: []
lan-kill:
  runs: 4
  workers: 32
  evaluations: 8000
  span_seconds: 158.885
  evaluations_per_second: 50.4
  dispatch_efficiency: 0.9041
  all_workers_matched_after_seconds_first_run: 40.559
  all_workers_matched_after_seconds_median: 40.296
  redispatched: 2382
  late_copies: 1918
  workers_lost: 1741
  equal_to_one_worker_study: true
  problems: []
