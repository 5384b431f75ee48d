# The hexapod's bus (docs/hexapod.md): 18 AX-12A, ids 1..18, on one half-duplex TTL bus behind a
# USB adapter, as on the PhantomX AX Mark II's controller. Joint order = the URDF's servo order
# (robot.urdf: [coxa, femur, tibia] of left_front, left_middle, left_rear, right_front,
# right_middle, right_rear); `id` is the servo on the bus, `name` the URDF joint it drives.
# Angle = direction * (units - 512) * 0.2933 deg + offset (`taugait bus calibrate` measures offsets).
# Not yet run on a real hexapod: the ids follow the PhantomX's wiring order only in being 1..18.
port: /dev/ttyUSB0
baud: 1000000
adapter_latency_ms: auto
read_margin_ms: 2
cycle_rate: 40              # Hz of bus cycles (sync write + reads); bench_bus measures what 18 servos allow
command_timeout: 0.5        # s without a fresh command -> hold position (watchdog)
limp_after: 0.0             # s more -> torque off (0 = never)
torque_limit: 1023
compliance_margin: 1
compliance_slope: 32
# Limits (rad), the URDF's: coxa +-81 deg, femur and tibia +-90 deg.
joints:
  - {id: 1, name: left_front_coxa, offset: 0.0, direction: 1, limit: 1.413717}
  - {id: 2, name: left_front_femur, offset: 0.0, direction: 1, limit: 1.570796}
  - {id: 3, name: left_front_tibia, offset: 0.0, direction: 1, limit: 1.570796}
  - {id: 4, name: left_middle_coxa, offset: 0.0, direction: 1, limit: 1.413717}
  - {id: 5, name: left_middle_femur, offset: 0.0, direction: 1, limit: 1.570796}
  - {id: 6, name: left_middle_tibia, offset: 0.0, direction: 1, limit: 1.570796}
  - {id: 7, name: left_rear_coxa, offset: 0.0, direction: 1, limit: 1.413717}
  - {id: 8, name: left_rear_femur, offset: 0.0, direction: 1, limit: 1.570796}
  - {id: 9, name: left_rear_tibia, offset: 0.0, direction: 1, limit: 1.570796}
  - {id: 10, name: right_front_coxa, offset: 0.0, direction: 1, limit: 1.413717}
  - {id: 11, name: right_front_femur, offset: 0.0, direction: 1, limit: 1.570796}
  - {id: 12, name: right_front_tibia, offset: 0.0, direction: 1, limit: 1.570796}
  - {id: 13, name: right_middle_coxa, offset: 0.0, direction: 1, limit: 1.413717}
  - {id: 14, name: right_middle_femur, offset: 0.0, direction: 1, limit: 1.570796}
  - {id: 15, name: right_middle_tibia, offset: 0.0, direction: 1, limit: 1.570796}
  - {id: 16, name: right_rear_coxa, offset: 0.0, direction: 1, limit: 1.413717}
  - {id: 17, name: right_rear_femur, offset: 0.0, direction: 1, limit: 1.570796}
  - {id: 18, name: right_rear_tibia, offset: 0.0, direction: 1, limit: 1.570796}
leg_limit: 1.570796
midline_limit: 0.4014257279586958   # unused: the hexapod has no midline joint
# Shutdown: femurs up, tibias in (rad), the body lowered onto its belly; then torque off.
crouch: [0.0, 0.6, -0.6, 0.0, 0.6, -0.6, 0.0, 0.6, -0.6, 0.0, 0.6, -0.6, 0.0, 0.6, -0.6, 0.0, 0.6, -0.6]
crouch_time: 1.0
startup_timeout: 1.0
missing_servo: wait
ramp_time: 2.0
ramp_speed: 1.0
rejoin_after: 0.25
max_temperature: 65
min_voltage: 9.0
max_voltage: 12.6
overload_alarm_count: 3
overload_alarm_window: 10
