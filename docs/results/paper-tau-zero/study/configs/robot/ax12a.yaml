# Dynamixel AX-12A servo model (ROBOTIS AX-12A e-Manual: control table, compliance, speed and torque).
# Goals are quantised to the servo's units (0.2933 deg, 512 = centre) and clamped to the joint
# limits. Position control follows the compliance law: no drive within `compliance_margin` of the
# goal, then drive rising from `punch` to full over `compliance_slope` units. The motor is a DC
# motor: full drive gives the linear torque-speed line from `stall_torque` at rest to zero at
# `no_load_speed` (12 V). Readings are quantised like the servo's registers.
stall_torque: 1.5          # N m at 12 V [P]
no_load_speed: 6.18        # rad/s at 12 V (59 rpm, 0.169 s per 60 degrees) [P]
compliance_margin: 1       # units, CW and CCW (default) [P]
compliance_slope: 32       # units (default 32) [P]
punch: 32                  # of 1023, the drive at the edge of the margin (default 32) [P]
torque_limit: 1023         # of 1023 (Torque Limit register; Max Torque default) [P]
# Overload shutdown (alarm): sustained load above `overload_torque` for `overload_time` sets
# Torque Limit to 0 (limp) and raises the overload error bit, as the real servo does (docs/hardware.md 1, Alarms).
overload_shutdown: false
overload_torque: 1.2       # N m [E]
overload_time: 1.0         # s [E]
# Temperature: first-order, heated by copper losses ~ torque^2 [E].
ambient_temperature: 30.0  # deg C
heating: 6.0               # deg C per second at stall torque [E]
cooling_time: 60.0         # s [E]
