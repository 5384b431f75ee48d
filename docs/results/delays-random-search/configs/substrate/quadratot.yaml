# Written by `taugait experiment` for the experiment 'delays-random-search': substrate/quadratot.yaml with these keys changed: oscillator.
weight_threshold: 0.0111
max_weight: 0.111
max_delay_ticks: 10
tick_rate: 160.0
gait_frequency: 1.32
oscillator: false
add_distance_input: true
squash_inputs: true
inputs:
  - {x: -0.3536, y: 0.3536, role: joint 0}
  - {x: -0.3536, y: 0.1178, role: joint 1}
  - {x: -0.3536, y: -0.1178, role: joint 3}
  - {x: -0.3536, y: -0.3536, role: joint 2}
  - {x: 0.0, y: 0.3536, role: sin}
  - {x: 0.0, y: 0.1178, role: joint 8}
  - {x: 0.0, y: -0.1178, role: cos}
  - {x: 0.3536, y: 0.3536, role: joint 6}
  - {x: 0.3536, y: 0.1178, role: joint 7}
  - {x: 0.3536, y: -0.1178, role: joint 5}
  - {x: 0.3536, y: -0.3536, role: joint 4}
hidden:
  - {x: -0.3536, y: 0.3536}
  - {x: -0.3536, y: 0.1178}
  - {x: -0.3536, y: -0.1178}
  - {x: -0.3536, y: -0.3536}
  - {x: 0.0, y: 0.3536}
  - {x: 0.0, y: 0.1178}
  - {x: 0.0, y: -0.1178}
  - {x: 0.0, y: -0.3536}
  - {x: 0.3536, y: 0.3536}
  - {x: 0.3536, y: 0.1178}
  - {x: 0.3536, y: -0.1178}
  - {x: 0.3536, y: -0.3536}
outputs:
  - {x: -0.3536, y: 0.3536, role: joint 0}
  - {x: -0.3536, y: 0.1178, role: joint 1}
  - {x: -0.3536, y: -0.1178, role: joint 3}
  - {x: -0.3536, y: -0.3536, role: joint 2}
  - {x: 0.0, y: 0.1178, role: joint 8}
  - {x: 0.3536, y: 0.3536, role: joint 6}
  - {x: 0.3536, y: 0.1178, role: joint 7}
  - {x: 0.3536, y: -0.1178, role: joint 5}
  - {x: 0.3536, y: -0.3536, role: joint 4}
