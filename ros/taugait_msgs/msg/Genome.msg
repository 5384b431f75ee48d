# A CPPN genome (taugait idl/genome.idl).
uint32 GENOME_MAX_NODES=256
uint32 GENOME_MAX_CONNECTIONS=2048

uint64 id
string<=16 method
uint32 num_inputs
uint32 num_outputs
NodeGene[<=256] nodes
ConnectionGene[<=2048] connections
