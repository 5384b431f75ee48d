# checksum fnv1a64 45464204309b8b57
taugait_genome: 1
method: tau-hyperneat
info:
  distance: 1.1247294594968875
  fitness: 10
  fitness_distance: 10
  fitness_frequency: 10
  generation: 30
  phi_0: 1.8000000000000365
  phi_1: 1.7000000000000184
  phi_2: 1.8000000000000365
  phi_3: 1.8000000000000365
  phi_4: 1.7000000000000344
genome:
  id: 3020
  inputs: 5
  outputs: 4
  nodes:
    - {id: 0, kind: input, activation: sigmoid}
    - {id: 1, kind: input, activation: sigmoid}
    - {id: 2, kind: input, activation: sine}
    - {id: 3, kind: input, activation: identity}
    - {id: 4, kind: input, activation: sigmoid}
    - {id: 5, kind: output, activation: identity}
    - {id: 6, kind: output, activation: identity}
    - {id: 7, kind: output, activation: sigmoid}
    - {id: 8, kind: output, activation: cosine}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: -0.10214458232301032, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: 0.49328511379997486, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: -0.18175664734924285, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: 1.3919028154973823, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: 0.4365410293594334, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: -0.3364488182588185, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: 0.32711518459789635, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: 0.03264004727133646, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: 0.693130846695714, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: 0.8362069857459384, enabled: true}
    - {innovation: 10, source: 0, target: 7, weight: -0.0809402656518684, enabled: true}
    - {innovation: 11, source: 1, target: 7, weight: 0.7646008380455601, enabled: true}
    - {innovation: 12, source: 2, target: 7, weight: -0.7232090081427786, enabled: true}
    - {innovation: 13, source: 3, target: 7, weight: 0.5830570192887092, enabled: true}
    - {innovation: 14, source: 4, target: 7, weight: -0.6152978787488452, enabled: true}
    - {innovation: 15, source: 0, target: 8, weight: -2.0638710883581917, enabled: true}
    - {innovation: 16, source: 1, target: 8, weight: -1.1672726931051565, enabled: true}
    - {innovation: 17, source: 2, target: 8, weight: 0.9301362626267394, enabled: true}
    - {innovation: 18, source: 3, target: 8, weight: -1.31113919994046, enabled: true}
    - {innovation: 19, source: 4, target: 8, weight: -0.02945345152503992, enabled: true}
