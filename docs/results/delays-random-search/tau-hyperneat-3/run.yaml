# checksum fnv1a64 04f6fab32bb7eff8
taugait_run: 1
run_id: tau-hyperneat-3-f898e2f9
method: tau-hyperneat
seed: 3
generations: 100
population: 100
neat_config: ../configs/neat/paper.yaml
config_dir: ../configs
local: false
setup_fingerprint: fp3 robot/quadratot.urdf=88c7c975 robot/ax12a.yaml=cf1d2bb1 sim/bullet.yaml=bc80e483 sim/trial.yaml=9b0de245 substrate/quadratot.yaml=746b0bf8
sessions:
  - commit: bb75f1590e0bfef3a1926a8cec6dcf27de1d4e52
    build_type: RelWithDebInfo
    setup_fingerprint: fp3 robot/quadratot.urdf=88c7c975 robot/ax12a.yaml=cf1d2bb1 sim/bullet.yaml=bc80e483 sim/trial.yaml=9b0de245 substrate/quadratot.yaml=746b0bf8
    started: 2026-12-24T17:40:17Z
