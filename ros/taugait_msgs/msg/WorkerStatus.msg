# A worker's presence (taugait idl/evaluation.idl).
string<=64 worker_id
string<=64 host
uint32 capacity
uint64 completed
int32 stamp_sec
uint32 stamp_nanosec
string<=256 setup_fingerprint
