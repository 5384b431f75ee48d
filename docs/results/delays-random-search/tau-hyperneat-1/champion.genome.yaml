# checksum fnv1a64 cfc96cd63dfdf94b
taugait_genome: 1
method: tau-hyperneat
info:
  distance: 0.7895534808750679
  fitness: 8.707510364753707
  fitness_distance: 8.707510364753707
  fitness_frequency: 10
  generation: 71
  phi_0: 1.1500000000000234
  phi_1: 1.2000000000000244
  phi_2: 1.2000000000000244
  phi_3: 1.2000000000000244
  phi_4: 1.1000000000000223
genome:
  id: 7108
  inputs: 5
  outputs: 4
  nodes:
    - {id: 0, kind: input, activation: sigmoid}
    - {id: 1, kind: input, activation: sigmoid}
    - {id: 2, kind: input, activation: sigmoid}
    - {id: 3, kind: input, activation: sigmoid}
    - {id: 4, kind: input, activation: sigmoid}
    - {id: 5, kind: output, activation: sigmoid}
    - {id: 6, kind: output, activation: sigmoid}
    - {id: 7, kind: output, activation: sigmoid}
    - {id: 8, kind: output, activation: sigmoid}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: -0.42964557569682804, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: 0.09703584992916348, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: 0.5707737196613871, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: 0.4732908028191698, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: 0.01779172967620446, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: -0.8821775436888175, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: 0.21009246869848064, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: -0.3657642458662478, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: -0.42872913478943353, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: 0.649409425841097, enabled: true}
    - {innovation: 10, source: 0, target: 7, weight: -0.21031286533407534, enabled: true}
    - {innovation: 11, source: 1, target: 7, weight: 0.8847830874470681, enabled: true}
    - {innovation: 12, source: 2, target: 7, weight: -0.673672647746205, enabled: true}
    - {innovation: 13, source: 3, target: 7, weight: 0.019731781089500577, enabled: true}
    - {innovation: 14, source: 4, target: 7, weight: -0.5899096225054308, enabled: true}
    - {innovation: 15, source: 0, target: 8, weight: -0.6429757505692275, enabled: true}
    - {innovation: 16, source: 1, target: 8, weight: 0.2719149770663194, enabled: true}
    - {innovation: 17, source: 2, target: 8, weight: 0.36536871938184357, enabled: true}
    - {innovation: 18, source: 3, target: 8, weight: 0.7260206100931872, enabled: true}
    - {innovation: 19, source: 4, target: 8, weight: -0.234432537081682, enabled: true}
