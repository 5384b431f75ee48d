# The best genome of a run so far (taugait idl/run.idl).
string<=64 run_id
uint32 generation
float64 fitness
float64 fitness_distance
float64 fitness_frequency
float64 distance
Genome genome
