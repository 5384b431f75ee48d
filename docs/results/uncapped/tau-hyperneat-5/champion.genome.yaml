# checksum bc679aa58550f91b
taugait_genome: 1
method: tau-hyperneat
info:
  distance: 2.1169258999318217
  fitness: 21.169258999318217
  fitness_distance: 21.169258999318217
  fitness_frequency: 10
  generation: 92
  phi_0: 1.3000000000000262
  phi_1: 1.3000000000000262
  phi_2: 1.3000000000000262
  phi_3: 1.3000000000000262
  phi_4: 1.3000000000000262
genome:
  id: 9201
  inputs: 5
  outputs: 4
  nodes:
    - {id: 0, kind: input, activation: cosine}
    - {id: 1, kind: input, activation: cosine}
    - {id: 2, kind: input, activation: cosine}
    - {id: 3, kind: input, activation: sigmoid}
    - {id: 4, kind: input, activation: sigmoid}
    - {id: 5, kind: output, activation: cosine}
    - {id: 6, kind: output, activation: cosine}
    - {id: 7, kind: output, activation: sine}
    - {id: 8, kind: output, activation: identity}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: -3.4149906248869115, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: -0.5179923896775281, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: 0.507598701191465, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: 0.4717437736634096, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: 0.9317181911930147, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: -0.04306003499566663, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: -1.1723725581563142, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: 0.8026373506742566, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: -0.48835828955975397, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: 2.2581180551509186, enabled: true}
    - {innovation: 10, source: 0, target: 7, weight: -0.08634409866521295, enabled: true}
    - {innovation: 11, source: 1, target: 7, weight: -0.3435549454150497, enabled: true}
    - {innovation: 12, source: 2, target: 7, weight: 0.42269932530510534, enabled: true}
    - {innovation: 13, source: 3, target: 7, weight: -0.8793737785436408, enabled: true}
    - {innovation: 14, source: 4, target: 7, weight: 1.9590543291870357, enabled: true}
    - {innovation: 15, source: 0, target: 8, weight: -3.061811034166622, enabled: true}
    - {innovation: 16, source: 1, target: 8, weight: -2.645599617344319, enabled: true}
    - {innovation: 17, source: 2, target: 8, weight: -2.9345933256288452, enabled: true}
    - {innovation: 18, source: 3, target: 8, weight: -0.6063466667914359, enabled: true}
    - {innovation: 19, source: 4, target: 8, weight: 0.5124672157226435, enabled: true}
