# A CPPN node gene (taugait idl/genome.idl).
uint8 NODE_INPUT=0
uint8 NODE_OUTPUT=1
uint8 NODE_HIDDEN=2

uint32 id
uint8 kind
string<=16 activation
