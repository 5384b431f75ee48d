# checksum fnv1a64 7c98ec8775ffab7d
taugait_genome: 1
method: tau-hyperneat
info:
  distance: 1.2034695036489385
  fitness: 10
  fitness_distance: 10
  fitness_frequency: 10
  generation: 2
  phi_0: 1.3000000000000262
  phi_1: 1.3000000000000262
  phi_2: 1.3000000000000262
  phi_3: 1.3000000000000262
  phi_4: 1.3000000000000262
genome:
  id: 207
  inputs: 5
  outputs: 4
  nodes:
    - {id: 0, kind: input, activation: sine}
    - {id: 1, kind: input, activation: sigmoid}
    - {id: 2, kind: input, activation: sigmoid}
    - {id: 3, kind: input, activation: sigmoid}
    - {id: 4, kind: input, activation: sigmoid}
    - {id: 5, kind: output, activation: identity}
    - {id: 6, kind: output, activation: sigmoid}
    - {id: 7, kind: output, activation: cosine}
    - {id: 8, kind: output, activation: sigmoid}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: 0.10861318014205762, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: 0.04214639765314265, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: 0.014872586339904625, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: 0.2830136361723494, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: 0.3044792940688892, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: -0.4753625895163478, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: -0.18052063057055082, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: 0.1675231276870208, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: -0.6632711227245187, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: 0.7413158530495207, enabled: true}
    - {innovation: 10, source: 0, target: 7, weight: -0.04151178502801345, enabled: true}
    - {innovation: 11, source: 1, target: 7, weight: -0.3757605028741347, enabled: true}
    - {innovation: 12, source: 2, target: 7, weight: -0.7529938828569109, enabled: true}
    - {innovation: 13, source: 3, target: 7, weight: 0.13280074346489634, enabled: true}
    - {innovation: 14, source: 4, target: 7, weight: 0.6910483199238509, enabled: true}
    - {innovation: 15, source: 0, target: 8, weight: -0.8430222255064799, enabled: true}
    - {innovation: 16, source: 1, target: 8, weight: -0.6679869332692321, enabled: true}
    - {innovation: 17, source: 2, target: 8, weight: 0.04070796869548815, enabled: true}
    - {innovation: 18, source: 3, target: 8, weight: -0.2429884727184498, enabled: true}
    - {innovation: 19, source: 4, target: 8, weight: 0.837006191081479, enabled: true}
