# checksum b08674a005ec4b9b
taugait_genome: 1
method: tau-hyperneat
info:
  distance: 1.1260270274231239
  fitness: 10
  fitness_distance: 10
  fitness_frequency: 10
  generation: 18
  phi_0: 1.7000000000000344
  phi_1: 1.7500000000000355
  phi_2: 1.7500000000000355
  phi_3: 1.7000000000000344
  phi_4: 1.7000000000000344
genome:
  id: 1869
  inputs: 5
  outputs: 4
  nodes:
    - {id: 0, kind: input, activation: sigmoid}
    - {id: 1, kind: input, activation: sigmoid}
    - {id: 2, kind: input, activation: sigmoid}
    - {id: 3, kind: input, activation: sine}
    - {id: 4, kind: input, activation: sigmoid}
    - {id: 5, kind: output, activation: sigmoid}
    - {id: 6, kind: output, activation: cosine}
    - {id: 7, kind: output, activation: sigmoid}
    - {id: 8, kind: output, activation: sigmoid}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: -0.6868740553136362, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: -1.1386809481246405, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: -1.2877894931961331, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: -1.6585196909192113, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: 0.9943398782169124, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: 1.3597353170390973, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: 0.8176806210756536, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: -0.4969052158749008, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: -0.6996921039140593, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: 0.8985873346781963, enabled: true}
    - {innovation: 10, source: 0, target: 7, weight: 0.2231040620885419, enabled: true}
    - {innovation: 11, source: 1, target: 7, weight: -0.1989922555874919, enabled: true}
    - {innovation: 12, source: 2, target: 7, weight: 0.03705872940394081, enabled: true}
    - {innovation: 13, source: 3, target: 7, weight: 0.6936436196953184, enabled: true}
    - {innovation: 14, source: 4, target: 7, weight: 0.9118568533095719, enabled: true}
    - {innovation: 15, source: 0, target: 8, weight: 0.34321114030400346, enabled: true}
    - {innovation: 16, source: 1, target: 8, weight: -1.6608175817216433, enabled: true}
    - {innovation: 17, source: 2, target: 8, weight: -1.9380577197511062, enabled: true}
    - {innovation: 18, source: 3, target: 8, weight: 0.878332493331841, enabled: true}
    - {innovation: 19, source: 4, target: 8, weight: 0.4673216152718366, enabled: true}
