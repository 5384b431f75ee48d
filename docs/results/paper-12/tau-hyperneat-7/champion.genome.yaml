# checksum f692a99e511fb261
taugait_genome: 1
method: tau-hyperneat
info:
  distance: 1.3953331029640808
  fitness: 10
  fitness_distance: 10
  fitness_frequency: 10
  generation: 12
  phi_0: 1.3000000000000262
  phi_1: 1.3000000000000262
  phi_2: 1.2000000000000244
  phi_3: 1.2000000000000244
  phi_4: 1.3000000000000262
genome:
  id: 1268
  inputs: 5
  outputs: 4
  nodes:
    - {id: 0, kind: input, activation: sigmoid}
    - {id: 1, kind: input, activation: cosine}
    - {id: 2, kind: input, activation: sigmoid}
    - {id: 3, kind: input, activation: gaussian}
    - {id: 4, kind: input, activation: sigmoid}
    - {id: 5, kind: output, activation: sine}
    - {id: 6, kind: output, activation: sigmoid}
    - {id: 7, kind: output, activation: identity}
    - {id: 8, kind: output, activation: sigmoid}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: -0.9163704598763964, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: -0.21595761915021272, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: -2.248264933395195, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: -0.09304853212046947, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: 0.44348772031707473, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: -1.0312646478604321, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: 0.9326911938634284, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: 0.11789672922098698, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: 0.7637349702208241, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: 0.868434857817109, enabled: true}
    - {innovation: 10, source: 0, target: 7, weight: -0.8284870333973269, enabled: true}
    - {innovation: 11, source: 1, target: 7, weight: -0.8728810951565766, enabled: true}
    - {innovation: 12, source: 2, target: 7, weight: -0.5237501852330981, enabled: true}
    - {innovation: 13, source: 3, target: 7, weight: 0.608177896682347, enabled: true}
    - {innovation: 14, source: 4, target: 7, weight: -0.09062249360504382, enabled: true}
    - {innovation: 15, source: 0, target: 8, weight: -1.8097898534514827, enabled: true}
    - {innovation: 16, source: 1, target: 8, weight: 0.6463209152163352, enabled: true}
    - {innovation: 17, source: 2, target: 8, weight: 1.3033294808436393, enabled: true}
    - {innovation: 18, source: 3, target: 8, weight: -1.3907655201087197, enabled: true}
    - {innovation: 19, source: 4, target: 8, weight: -0.24689129223479428, enabled: true}
