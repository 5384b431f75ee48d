# checksum fnv1a64 2fdfde880badfd2d
taugait_run: 1
run_id: hyperneat-4-f072ac34
method: hyperneat
seed: 4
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
    started: 2026-12-24T22:06:57Z
