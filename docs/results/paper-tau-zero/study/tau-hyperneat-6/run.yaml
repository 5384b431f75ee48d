# checksum fnv1a64 20a46507a0db713c
taugait_run: 1
run_id: tau-hyperneat-6-d6707c8a
method: tau-hyperneat
seed: 6
generations: 100
population: 100
neat_config: ../configs/neat/paper.yaml
config_dir: ../configs
local: false
setup_fingerprint: fp3 robot/quadratot.urdf=88c7c975 robot/ax12a.yaml=cf1d2bb1 sim/bullet.yaml=bc80e483 sim/trial.yaml=bb4e961a substrate/quadratot.yaml=7a25d0d0
sessions:
  - commit: 8e4fed73b8172c783f46170616c8974d07733d5c
    build_type: RelWithDebInfo
    setup_fingerprint: fp3 robot/quadratot.urdf=88c7c975 robot/ax12a.yaml=cf1d2bb1 sim/bullet.yaml=bc80e483 sim/trial.yaml=bb4e961a substrate/quadratot.yaml=7a25d0d0
    started: 2026-12-24T22:52:46Z
  - commit: 8e4fed73b8172c783f46170616c8974d07733d5c
    build_type: RelWithDebInfo
    setup_fingerprint: fp3 robot/quadratot.urdf=88c7c975 robot/ax12a.yaml=cf1d2bb1 sim/bullet.yaml=bc80e483 sim/trial.yaml=bb4e961a substrate/quadratot.yaml=7a25d0d0
    started: 2026-12-25T00:06:37Z
