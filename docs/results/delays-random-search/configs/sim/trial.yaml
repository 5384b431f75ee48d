# Written by `taugait experiment` for the experiment 'delays-random-search': sim/trial.yaml with these keys changed: frequency_rule, still_leg_fails.
control_rate: 160.0
duration: 6.0
settle_time: 0.5
frequency_window_start: 1.0
frequency_hysteresis: 0.005118
frequency_signal: commanded
frequency_rule: sustained
legs: [[0, 1], [2, 3], [4, 5], [6, 7], [8]]
target_distance: 1.0
distance_sigma: 0.4
target_frequency: 1.32
frequency_sigma: 0.7
frequency_saturation: 6.5
fall_policy: fail
record_signals: false
frequency_unit: cycles
command_averaging: 1
distance_window_start: 0.0
still_leg_fails: true
distance_cap: true
combine: min
command_latency_ticks: 0
