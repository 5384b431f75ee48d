# The substrate of the paper (section 4.2, Figure 4): three layers on a 3 x 4 grid,
# x in {-0.3536, 0, 0.3536}, y in {0.3536, 0.1178, -0.1178, -0.3536}.
# The input layer uses 11 of the 12 cells (9 joints + sin + cos), hidden all 12, output 9.
#
# Which cell carries which joint is not in the paper's text; we lay the grid out like the robot
# seen from above (docs/hardware.md 6: servos 0/1 upper-left leg, 2/3 lower-left, 4/5 lower-right,
# 6/7 upper-right, 8 on the midline): left legs in the left column, right legs in the right,
# hips at the outer rows, the midline joint and the oscillators in the middle column. So
# HyperNEAT's geometry reflects the body's left-right and front-back symmetry.

# A link is expressed when |w_cppn| > weight_threshold; expressed weights are mapped linearly so
# that +-threshold -> 0 and +-1 -> +-max_weight (the paper's code, Quadratot: 0.0111 and 0.111).
weight_threshold: 0.0111
max_weight: 0.111
# tau-HyperNEAT delays: round(max_delay_ticks / 2 * (tau + 1)) ticks for tau in [-1, 1];
# 10 ticks at 160 Hz = 62.5 ms (the paper's maximal delay).
max_delay_ticks: 10
tick_rate: 160.0
gait_frequency: 1.32        # Hz of the sin/cos inputs
oscillator: true            # false: the sin/cos cells carry a constant 1 (no drive; free rhythm)
add_distance_input: true    # CPPN inputs (x1, y1, x2, y2, |p1 - p2|)
squash_inputs: true         # input nodes pass values through the sigmoid (the paper's code)

inputs:
  - {x: -0.3536, y:  0.3536, role: joint 0}   # leg 0 (upper left) hip
  - {x: -0.3536, y:  0.1178, role: joint 1}   # leg 0 knee
  - {x: -0.3536, y: -0.1178, role: joint 3}   # leg 1 (lower left) knee
  - {x: -0.3536, y: -0.3536, role: joint 2}   # leg 1 hip
  - {x:  0.0,    y:  0.3536, role: sin}
  - {x:  0.0,    y:  0.1178, role: joint 8}   # midline
  - {x:  0.0,    y: -0.1178, role: cos}
  - {x:  0.3536, y:  0.3536, role: joint 6}   # leg 3 (upper right) hip
  - {x:  0.3536, y:  0.1178, role: joint 7}   # leg 3 knee
  - {x:  0.3536, y: -0.1178, role: joint 5}   # leg 2 (lower right) knee
  - {x:  0.3536, y: -0.3536, role: joint 4}   # leg 2 hip
hidden:
  - {x: -0.3536, y:  0.3536}
  - {x: -0.3536, y:  0.1178}
  - {x: -0.3536, y: -0.1178}
  - {x: -0.3536, y: -0.3536}
  - {x:  0.0,    y:  0.3536}
  - {x:  0.0,    y:  0.1178}
  - {x:  0.0,    y: -0.1178}
  - {x:  0.0,    y: -0.3536}
  - {x:  0.3536, y:  0.3536}
  - {x:  0.3536, y:  0.1178}
  - {x:  0.3536, y: -0.1178}
  - {x:  0.3536, y: -0.3536}
outputs:
  - {x: -0.3536, y:  0.3536, role: joint 0}
  - {x: -0.3536, y:  0.1178, role: joint 1}
  - {x: -0.3536, y: -0.1178, role: joint 3}
  - {x: -0.3536, y: -0.3536, role: joint 2}
  - {x:  0.0,    y:  0.1178, role: joint 8}
  - {x:  0.3536, y:  0.3536, role: joint 6}
  - {x:  0.3536, y:  0.1178, role: joint 7}
  - {x:  0.3536, y: -0.1178, role: joint 5}
  - {x:  0.3536, y: -0.3536, role: joint 4}
