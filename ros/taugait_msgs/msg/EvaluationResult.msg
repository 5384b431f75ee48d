# A worker's score of one trial (taugait idl/evaluation.idl).
uint32 LEG_MAX=32

string<=64 run_id
uint32 generation
uint64 request_id
uint64 genome_id
string<=64 worker_id
float64 fitness
float64 fitness_distance
float64 fitness_frequency
float64 distance
float64[<=32] leg_frequency
bool fell
float64 wall_time
string<=256 error
