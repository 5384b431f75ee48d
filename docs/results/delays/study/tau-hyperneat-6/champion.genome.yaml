# checksum fnv1a64 6ad436a2867fd0b4
taugait_genome: 1
method: tau-hyperneat
info:
  distance: 1.5212249276279537
  fitness: 10
  fitness_distance: 10
  fitness_frequency: 10
  generation: 10
  phi_0: 1.7000000000000344
  phi_1: 1.8000000000000365
  phi_2: 1.8000000000000365
  phi_3: 1.7000000000000344
  phi_4: 1.7000000000000344
genome:
  id: 1007
  inputs: 5
  outputs: 4
  nodes:
    - {id: 0, kind: input, activation: sigmoid}
    - {id: 1, kind: input, activation: sigmoid}
    - {id: 2, kind: input, activation: identity}
    - {id: 3, kind: input, activation: sine}
    - {id: 4, kind: input, activation: sigmoid}
    - {id: 5, kind: output, activation: sigmoid}
    - {id: 6, kind: output, activation: identity}
    - {id: 7, kind: output, activation: identity}
    - {id: 8, kind: output, activation: sine}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: -1.2313141536227563, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: 1.2128622223122323, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: -0.23387892908729468, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: -1.5689998026825622, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: 0.4318083959989055, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: 0.5786296883816662, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: -0.44507508798524986, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: -0.028631634647599213, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: 0.7629440675921811, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: 0.4777529204626384, enabled: true}
    - {innovation: 10, source: 0, target: 7, weight: -0.6022768742547099, enabled: true}
    - {innovation: 11, source: 1, target: 7, weight: -0.9288747865336359, enabled: true}
    - {innovation: 12, source: 2, target: 7, weight: -0.5675172953826357, enabled: true}
    - {innovation: 13, source: 3, target: 7, weight: 1.1903943726660664, enabled: true}
    - {innovation: 14, source: 4, target: 7, weight: -1.0425321317147158, enabled: true}
    - {innovation: 15, source: 0, target: 8, weight: 1.3510787501790777, enabled: true}
    - {innovation: 16, source: 1, target: 8, weight: 1.4900142469020419, enabled: true}
    - {innovation: 17, source: 2, target: 8, weight: -0.2550094934306121, enabled: true}
    - {innovation: 18, source: 3, target: 8, weight: -0.6866538743768407, enabled: true}
    - {innovation: 19, source: 4, target: 8, weight: -1.625082044313881, enabled: true}
