# checksum fnv1a64 1f18c88361314aea
taugait_run: 1
run_id: tau-hyperneat-1-dff87cf5
method: tau-hyperneat
seed: 1
generations: 100
population: 100
neat_config: ../../../../configs/neat/paper.yaml
config_dir: ../../../../configs
local: false
robot: hexapod
setup_fingerprint: fp3 robots/hexapod/robot.urdf=ab41a0d1 robot/ax12a.yaml=cf1d2bb1 sim/bullet.yaml=bc80e483 sim/trial.yaml=bb4e961a robots/hexapod/substrate.yaml=06e493a4 robots/hexapod/legs.yaml=717b3215
sessions:
  - commit: 2b1af44374caaabbef115e812b3889b2ea0b02ba
    build_type: Release
    setup_fingerprint: fp3 robots/hexapod/robot.urdf=ab41a0d1 robot/ax12a.yaml=cf1d2bb1 sim/bullet.yaml=bc80e483 sim/trial.yaml=bb4e961a robots/hexapod/substrate.yaml=06e493a4 robots/hexapod/legs.yaml=717b3215
    started: 2026-12-25T14:50:01Z
