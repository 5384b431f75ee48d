# checksum 1662e746de3b431b
taugait_genome: 1
method: tau-hyperneat
info:
  distance: 2.4372861612698005
  fitness: 24.372861612698003
  fitness_distance: 24.372861612698003
  fitness_frequency: 10
  generation: 69
  phi_0: 1.3500000000000272
  phi_1: 1.3000000000000262
  phi_2: 1.3000000000000262
  phi_3: 1.3500000000000272
  phi_4: 1.3000000000000262
genome:
  id: 6906
  inputs: 5
  outputs: 4
  nodes:
    - {id: 0, kind: input, activation: identity}
    - {id: 1, kind: input, activation: gaussian}
    - {id: 2, kind: input, activation: gaussian}
    - {id: 3, kind: input, activation: sine}
    - {id: 4, kind: input, activation: identity}
    - {id: 5, kind: output, activation: sigmoid}
    - {id: 6, kind: output, activation: sine}
    - {id: 7, kind: output, activation: cosine}
    - {id: 8, kind: output, activation: sine}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: -0.44519780049445046, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: -1.294505137229872, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: 0.8538096996127963, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: -1.390835115023499, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: 0.33395476062556906, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: -0.6521837101804543, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: 1.3964767461410634, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: 2.702227166699739, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: 1.023728714532348, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: 0.29352926364101806, enabled: true}
    - {innovation: 10, source: 0, target: 7, weight: -0.03988962351398251, enabled: true}
    - {innovation: 11, source: 1, target: 7, weight: -0.27086926320396776, enabled: true}
    - {innovation: 12, source: 2, target: 7, weight: 2.1894254670065068, enabled: true}
    - {innovation: 13, source: 3, target: 7, weight: -2.7762193535656934, enabled: true}
    - {innovation: 14, source: 4, target: 7, weight: -0.3443904053737492, enabled: true}
    - {innovation: 15, source: 0, target: 8, weight: 1.8610646435744738, enabled: true}
    - {innovation: 16, source: 1, target: 8, weight: 0.20153883666012457, enabled: true}
    - {innovation: 17, source: 2, target: 8, weight: 0.5351982153920789, enabled: true}
    - {innovation: 18, source: 3, target: 8, weight: 0.08939834302916488, enabled: true}
    - {innovation: 19, source: 4, target: 8, weight: 0.6809631430006428, enabled: true}
