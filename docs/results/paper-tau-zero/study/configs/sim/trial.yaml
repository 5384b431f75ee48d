# A gait trial and the seed paper's fitness (equations 1-3).
control_rate: 160.0        # Hz, controller ticks with zero-order hold of each command
duration: 6.0              # s of trial (the paper: six seconds)
settle_time: 0.5           # s at the zero pose before the trial, so the robot rests on its feet
# Leg frequency phi_i: reversals of direction of each joint's commanded position, counted from
# `frequency_window_start` to the end, with a hysteresis of `frequency_hysteresis` rad (one servo
# unit) so quantisation noise is not counted; phi_i = reversals / 2 / window (cycles per second,
# the paper's text: a 1.32 Hz target), averaged over the joints of leg i. The paper's code counts
# direction changes per second instead (its / 2 averages a leg's two joints) against a 2.64
# target with the same sigma: `frequency_unit: reversals`, configs/sim/trial-paper-code.yaml.
frequency_window_start: 1.0
frequency_hysteresis: 0.005118
frequency_signal: commanded   # commanded | measured
# window: phi_i from the reversals of the whole window (the paper). sustained: the same when the
# window's two halves hold as many reversals, give or take one; else the quieter half's rate, so a
# rhythm that rings down after a few swings scores as the still leg it becomes (with
# still_leg_fails: true, F = 0). docs/results/free-rhythm/sustained/ shows what it changes.
frequency_rule: window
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
# The paper's text, where its code differs (trial-paper-code.yaml has the code's values):
frequency_unit: cycles       # cycles | reversals (direction changes per second)
command_averaging: 1         # motors get every tick (the code: the mean of 4 ticks, at 40 Hz)
distance_window_start: 0.0   # s: the distance from the trial's start (the code: from 1 s)
still_leg_fails: false       # a leg that never reverses only scores low (the code: F = 1e-5)
# Beyond the paper (configs/experiments/uncapped.yaml): whether F_d saturates at 10 past the
# target distance (false: 10 d / target_distance), and how F_d and F_m make F.
distance_cap: true           # false needs combine: product
combine: min                 # min: F = min(F_d, F_m); product: F = F_d F_m / 10
command_latency_ticks: 0     # ticks from controller to motors (experiment robustness varies it)
