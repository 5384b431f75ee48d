# checksum fnv1a64 c225028959649db3
taugait_genome: 1
method: tau-zero
info:
  distance: 1.5094079752129952
  fitness: 10
  fitness_distance: 10
  fitness_frequency: 10
  generation: 2
  phi_0: 1.3000000000000262
  phi_1: 1.4000000000000283
  phi_2: 1.4000000000000283
  phi_3: 1.3000000000000262
  phi_4: 1.3000000000000262
genome:
  id: 227
  inputs: 5
  outputs: 4
  nodes:
    - {id: 0, kind: input, activation: sigmoid}
    - {id: 1, kind: input, activation: sigmoid}
    - {id: 2, kind: input, activation: gaussian}
    - {id: 3, kind: input, activation: sigmoid}
    - {id: 4, kind: input, activation: sigmoid}
    - {id: 5, kind: output, activation: sigmoid}
    - {id: 6, kind: output, activation: sigmoid}
    - {id: 7, kind: output, activation: sigmoid}
    - {id: 8, kind: output, activation: sine}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: -1.0358764767338835, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: -1.661100170061602, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: 0.24010747483407768, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: -0.07048704511642884, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: 0.47218291879243324, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: 0.657595169549868, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: 0.4241677959530843, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: 0.47414085190131655, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: 0.25173080105335727, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: -0.6284131223972625, enabled: true}
    - {innovation: 10, source: 0, target: 7, weight: 0.1814491935259257, enabled: true}
    - {innovation: 11, source: 1, target: 7, weight: 0.7371079586738897, enabled: true}
    - {innovation: 12, source: 2, target: 7, weight: -0.8607865888910349, enabled: true}
    - {innovation: 13, source: 3, target: 7, weight: -1.5837169495323407, enabled: true}
    - {innovation: 14, source: 4, target: 7, weight: -0.8698377256350054, enabled: true}
    - {innovation: 15, source: 0, target: 8, weight: -0.9936354271762882, enabled: true}
    - {innovation: 16, source: 1, target: 8, weight: -0.6779988254753382, enabled: true}
    - {innovation: 17, source: 2, target: 8, weight: 0.04382331378122087, enabled: true}
    - {innovation: 18, source: 3, target: 8, weight: -0.680280601520378, enabled: true}
    - {innovation: 19, source: 4, target: 8, weight: -0.8759962200221936, enabled: true}
