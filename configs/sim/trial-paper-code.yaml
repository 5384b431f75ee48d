# The trial as the paper's code runs it (osilvam's QUADRATOT experiment), where it differs from the
# paper's text. Use it in place of configs/sim/trial.yaml in a copy of configs/ (the set-up
# fingerprint then tells a worker with the other file apart).
control_rate: 160.0        # Hz: the network ticks at 160 Hz ...
command_averaging: 4       # ... and the motors get the mean of 4 ticks, at 40 Hz
duration: 6.0
settle_time: 0.5
frequency_window_start: 1.0
frequency_hysteresis: 0.005118
frequency_signal: commanded
frequency_unit: reversals  # direction changes per second: a leg's two joints summed / 2 ...
target_frequency: 2.64     # ... so the target is 2 x 1.32 ...
frequency_sigma: 0.7       # ... with the same sigma: half as wide as the text's, in cycles
frequency_saturation: 6.5
legs: [[0, 1], [2, 3], [4, 5], [6, 7], [8]]
target_distance: 1.0
distance_sigma: 0.4
distance_window_start: 1.0 # the code measures the displacement from 1 s
still_leg_fails: true      # no direction changes: FAILED_FITNESS (1e-5; here 0)
fall_policy: fail          # any collision fails the trial
record_signals: false
