# checksum fnv1a64 fdeb20886f11316f
taugait_run: 1
run_id: hyperneat-11-ca0731c4
method: hyperneat
seed: 11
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
    started: 2026-12-24T14:17:45Z
