# Base pose and twist in the world frame, z up (taugait idl/odometry.idl).
int32 stamp_sec
uint32 stamp_nanosec
uint64 seq
float64 sim_time
float64[3] position
float64[4] orientation
float64[3] linear_velocity
float64[3] angular_velocity
bool torso_contact
string<=32 source
