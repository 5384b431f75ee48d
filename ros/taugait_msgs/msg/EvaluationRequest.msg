# One trial for a worker (taugait idl/evaluation.idl).
string<=64 run_id
uint32 generation
uint64 request_id
string<=64 worker_id
Genome genome
float64 trial_duration
float64 control_rate
string<=256 setup_fingerprint
