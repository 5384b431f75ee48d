# The real Quadratot's bus (robot.md 1.3, 2): nine AX-12A on one half-duplex TTL bus behind a USB
# adapter. Joint order = taugait's (services/robot/robot.hpp); `id` is the servo on the bus.
# Angle = direction * (units - 512) * 0.2933 deg + offset.
port: /dev/ttyUSB0
baud: 1000000
read_timeout_ms: 3          # our own; the vendor SDK's ~34 ms breaks a 25 ms bus cycle
cycle_rate: 40              # Hz of bus cycles (sync write + reads); joint_state still goes out at 160 Hz
command_timeout: 0.5        # s without a fresh command -> hold position (watchdog)
limp_after: 0.0             # s more -> torque off (0 = never)
torque_limit: 1023
compliance_margin: 1
compliance_slope: 32
joints:
  - {id: 0, offset: 0.0, direction: 1}   # upper_left_hip
  - {id: 1, offset: 0.0, direction: 1}   # upper_left_knee
  - {id: 2, offset: 0.0, direction: 1}   # lower_left_hip
  - {id: 3, offset: 0.0, direction: 1}   # lower_left_knee
  - {id: 4, offset: 0.0, direction: 1}   # lower_right_hip
  - {id: 5, offset: 0.0, direction: 1}   # lower_right_knee
  - {id: 6, offset: 0.0, direction: 1}   # upper_right_hip
  - {id: 7, offset: 0.0, direction: 1}   # upper_right_knee
  - {id: 8, offset: 0.0, direction: 1}   # midline
# Limits (rad), the URDF's: legs +-60 deg, midline +-23 deg.
leg_limit: 1.0471975511965976
midline_limit: 0.4014257279586958
# Shutdown: move to this pose (rad), then torque off.
crouch: [0.5, -0.5, 0.5, -0.5, 0.5, -0.5, 0.5, -0.5, 0.0]
crouch_time: 1.0
