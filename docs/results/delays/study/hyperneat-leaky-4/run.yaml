# checksum fnv1a64 dc3e8b0f0f68321e
taugait_run: 1
run_id: hyperneat-leaky-4-4bc80127
method: hyperneat-leaky
seed: 4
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
    started: 2026-12-24T01:50:46Z
  - commit: d7754b214ff3742ce3d2b8270618509f02512b82
    build_type: RelWithDebInfo
    setup_fingerprint: fp3 robot/quadratot.urdf=88c7c975 robot/ax12a.yaml=cf1d2bb1 sim/bullet.yaml=bc80e483 sim/trial.yaml=9b0de245 substrate/quadratot.yaml=746b0bf8
    started: 2026-12-24T03:35:33Z
  - commit: d7754b214ff3742ce3d2b8270618509f02512b82
    build_type: RelWithDebInfo
    setup_fingerprint: fp3 robot/quadratot.urdf=88c7c975 robot/ax12a.yaml=cf1d2bb1 sim/bullet.yaml=bc80e483 sim/trial.yaml=9b0de245 substrate/quadratot.yaml=746b0bf8
    started: 2026-12-24T04:35:52Z
  - commit: d7754b214ff3742ce3d2b8270618509f02512b82
    build_type: RelWithDebInfo
    setup_fingerprint: fp3 robot/quadratot.urdf=88c7c975 robot/ax12a.yaml=cf1d2bb1 sim/bullet.yaml=bc80e483 sim/trial.yaml=9b0de245 substrate/quadratot.yaml=746b0bf8
    started: 2026-12-24T05:14:20Z
