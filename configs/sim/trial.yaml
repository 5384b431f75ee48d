# A gait trial and the seed paper's fitness (equations 1-3).
control_rate: 160.0        # Hz, controller ticks with zero-order hold of each command
duration: 6.0              # s of trial (the paper: six seconds)
settle_time: 0.5           # s at the zero pose before the trial, so the robot rests on its feet
# Leg frequency phi_i: reversals of direction of each joint's commanded position, counted from
# `frequency_window_start` to the end, with a hysteresis of `frequency_hysteresis` rad (one servo
# unit) so quantisation noise is not counted; phi_i = reversals / 2 / window, averaged over the
# joints of leg i (the paper's code: direction changes / 2 / seconds).
frequency_window_start: 1.0
frequency_hysteresis: 0.005118
frequency_signal: commanded   # commanded | measured
# Legs for F_m (N_l = 5): four legs and the midline joint as a one-joint leg.
legs: [[0, 1], [2, 3], [4, 5], [6, 7], [8]]
target_distance: 1.0       # m, F_d saturates at 10 beyond it
distance_sigma: 0.4
target_frequency: 1.32     # Hz
frequency_sigma: 0.7
frequency_saturation: 6.5  # F(f_i) above this counts as 10
# A fall = either torso half touching the ground. fail: F = 0 (the paper's code: any collision
# fails the trial); stop: end the trial there and score it; ignore: carry on.
fall_policy: fail
record_signals: false
