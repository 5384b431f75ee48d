# checksum fnv1a64 9803724da89eb0b4
taugait_run: 1
run_id: hyperneat-12-e30ee5fa
method: hyperneat
seed: 12
generations: 100
population: 100
neat_config: ../configs/neat/paper.yaml
config_dir: ../configs
local: false
setup_fingerprint: fp3 robot/quadratot.urdf=88c7c975 robot/ax12a.yaml=cf1d2bb1 sim/bullet.yaml=bc80e483 sim/trial.yaml=9b0de245 substrate/quadratot.yaml=746b0bf8
sessions:
  - commit: d7754b214ff3742ce3d2b8270618509f02512b82
    build_type: RelWithDebInfo
    setup_fingerprint: fp3 robot/quadratot.urdf=88c7c975 robot/ax12a.yaml=cf1d2bb1 sim/bullet.yaml=bc80e483 sim/trial.yaml=9b0de245 substrate/quadratot.yaml=746b0bf8
    started: 2026-12-24T14:57:55Z
