# Joint goals of the Quadratot's nine servos (taugait idl/joint.idl). Joint order: [hip, knee] x
# legs 0..3, then the midline joint.
int32 stamp_sec
uint32 stamp_nanosec
uint64 seq
float64[9] position
bool has_speed
float64[9] speed
string<=32 source
