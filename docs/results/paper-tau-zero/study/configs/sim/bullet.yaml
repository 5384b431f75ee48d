# Bullet 3.24 btMultiBody settings of the simulator; each key says why (speed and accuracy: docs/simulator-performance.md).
# Physics is double precision (bullet-float64), stepped with stepSimulation(dt, 0): exactly one
# internal step per call, `substeps` calls per 160 Hz control tick. A fresh world per trial.
# 800 Hz: the cheapest rate that passes the convergence gate (bench_convergence, against
# 1920 Hz: median distance error <= 5 %, fall decision the same for >= 95 % and F within 0.5 for
# >= 90 % of the gaits, in the whole suite and in each of its parts; docs/simulator-performance.md).
# 480 Hz, the default before, fails it (F agrees for 51 %); so does 640 Hz (89 %).
substeps: 5                # physics steps per control tick: 5 -> 800 Hz
solver_iterations: 10      # 50 (pybullet's default) doubles the cost with no stability gain here
# The error-reduction parameters are per step: these are the 480 Hz values 0.2, 0.1, 0.2 x 3/5,
# so the correction per second (erp/dt), and with it the contact law, stays the same.
erp: 0.12                  # joint limits
contact_erp: 0.06          # Baumgarte contact correction per step (no split impulse for multibodies)
friction_erp: 0.12
linear_slop: 0.00001
residual_threshold: 0.0000001
gravity: 9.81              # m/s^2, along -z
ground_friction: 1.0
foot_friction: 0.7         # contact friction is the product of both: 0.7 [E; quadrasim used 0.5]
link_friction: 0.5         # other robot parts
restitution: 0.0
link_damping: 0.0          # btMultiBody defaults to 0.04 linear and angular; the servos damp the joints
self_collision: false      # legs never reach each other within the +-60 degree limits
collision_margin: 0.001    # m, on every shape we create (Bullet's default is 0.04)
spawn_clearance: 0.002     # m between the lowest point and the ground at spawn
max_joint_velocity: 20.0   # rad/s, Bullet's coordinate-velocity clamp (default 100)
