# checksum b3c4eeb4becab08a
taugait_genome: 1
method: tau-hyperneat
info:
  distance: 1.0574782215446565
  fitness: 10
  fitness_distance: 10
  fitness_frequency: 10
  generation: 17
  phi_0: 1.4000000000000283
  phi_1: 1.4000000000000283
  phi_2: 1.3000000000000262
  phi_3: 1.3000000000000262
  phi_4: 1.3000000000000262
genome:
  id: 1754
  inputs: 5
  outputs: 4
  nodes:
    - {id: 0, kind: input, activation: sigmoid}
    - {id: 1, kind: input, activation: sigmoid}
    - {id: 2, kind: input, activation: sigmoid}
    - {id: 3, kind: input, activation: sigmoid}
    - {id: 4, kind: input, activation: sigmoid}
    - {id: 5, kind: output, activation: sigmoid}
    - {id: 6, kind: output, activation: identity}
    - {id: 7, kind: output, activation: sine}
    - {id: 8, kind: output, activation: sigmoid}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: -0.846186331214208, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: 1.0730633522621835, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: -0.40851619634890957, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: 0.057239471284966204, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: 0.06033400831725355, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: 0.21047678612631415, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: -1.4110521595427956, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: -1.1322473487369438, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: 0.19294814141538952, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: -0.4578965564700767, enabled: true}
    - {innovation: 10, source: 0, target: 7, weight: -0.11761072981902056, enabled: true}
    - {innovation: 11, source: 1, target: 7, weight: 0.11733251805268727, enabled: true}
    - {innovation: 12, source: 2, target: 7, weight: -0.32282417088168125, enabled: true}
    - {innovation: 13, source: 3, target: 7, weight: 2.1780159906171783, enabled: true}
    - {innovation: 14, source: 4, target: 7, weight: 0.8733735183108824, enabled: true}
    - {innovation: 15, source: 0, target: 8, weight: 0.004656576694715697, enabled: true}
    - {innovation: 16, source: 1, target: 8, weight: -0.10118708553486333, enabled: true}
    - {innovation: 17, source: 2, target: 8, weight: 0.4016914212489613, enabled: true}
    - {innovation: 18, source: 3, target: 8, weight: -1.1143663088893616, enabled: true}
    - {innovation: 19, source: 4, target: 8, weight: -0.7783334454143686, enabled: true}
