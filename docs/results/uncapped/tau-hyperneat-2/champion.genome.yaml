# checksum d7964cd3212b75a1
taugait_genome: 1
method: tau-hyperneat
info:
  distance: 1.6633846069322245
  fitness: 16.633846069322246
  fitness_distance: 16.633846069322246
  fitness_frequency: 10
  generation: 35
  phi_0: 1.3000000000000262
  phi_1: 1.3000000000000262
  phi_2: 1.3000000000000262
  phi_3: 1.3000000000000262
  phi_4: 1.3000000000000262
genome:
  id: 3535
  inputs: 5
  outputs: 4
  nodes:
    - {id: 0, kind: input, activation: gaussian}
    - {id: 1, kind: input, activation: gaussian}
    - {id: 2, kind: input, activation: gaussian}
    - {id: 3, kind: input, activation: sine}
    - {id: 4, kind: input, activation: gaussian}
    - {id: 5, kind: output, activation: sine}
    - {id: 6, kind: output, activation: gaussian}
    - {id: 7, kind: output, activation: sine}
    - {id: 8, kind: output, activation: gaussian}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: 2.8583745901256417, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: -0.6670104485712587, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: 1.306684380007316, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: 0.24702679625016455, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: 0.3008660827305012, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: -0.010971366762867307, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: 0.6987207487226641, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: 0.8611402932992691, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: -0.5728014081203912, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: 0.27462852292546025, enabled: true}
    - {innovation: 10, source: 0, target: 7, weight: -0.8962607140070435, enabled: true}
    - {innovation: 11, source: 1, target: 7, weight: 0.02565349967366079, enabled: true}
    - {innovation: 12, source: 2, target: 7, weight: -0.15585624776618412, enabled: true}
    - {innovation: 13, source: 3, target: 7, weight: 0.25951246017732665, enabled: true}
    - {innovation: 14, source: 4, target: 7, weight: 0.5336347916076021, enabled: true}
    - {innovation: 15, source: 0, target: 8, weight: 0.222536446643742, enabled: true}
    - {innovation: 16, source: 1, target: 8, weight: 0.09443672781944837, enabled: true}
    - {innovation: 17, source: 2, target: 8, weight: -1.0640851970924061, enabled: true}
    - {innovation: 18, source: 3, target: 8, weight: -1.1732383590466644, enabled: true}
    - {innovation: 19, source: 4, target: 8, weight: -0.04869932231299012, enabled: true}
