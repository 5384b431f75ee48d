# One generation's statistics of an evolution run (taugait idl/run.idl).
string<=64 run_id
string<=16 method
uint32 generation
uint32 generations
uint32 population
float64 best_fitness
float64 mean_fitness
float64 stddev_fitness
float64 best_fitness_ever
uint32 species
float64 evaluations_per_second
float64 elapsed
float64 eta
int32 stamp_sec
uint32 stamp_nanosec
