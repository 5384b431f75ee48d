# A CPPN connection gene (taugait idl/genome.idl).
uint64 innovation
uint32 source
uint32 target
float64 weight
bool enabled
