# The hexapod's legs for F_m (N_l = 6): [coxa, femur, tibia] of each leg, in servo order
# (robot.urdf): left front, middle, rear, then right front, middle, rear.
legs: [[0, 1, 2], [3, 4, 5], [6, 7, 8], [9, 10, 11], [12, 13, 14], [15, 16, 17]]
