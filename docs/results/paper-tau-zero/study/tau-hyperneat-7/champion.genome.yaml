# checksum fnv1a64 1c583e639e6a1225
taugait_genome: 1
method: tau-hyperneat
info:
  distance: 1.329529603909248
  fitness: 10
  fitness_distance: 10
  fitness_frequency: 10
  generation: 7
  phi_0: 1.3500000000000272
  phi_1: 1.3000000000000262
  phi_2: 1.3000000000000262
  phi_3: 1.3000000000000262
  phi_4: 1.3000000000000262
genome:
  id: 722
  inputs: 5
  outputs: 4
  nodes:
    - {id: 0, kind: input, activation: sigmoid}
    - {id: 1, kind: input, activation: gaussian}
    - {id: 2, kind: input, activation: cosine}
    - {id: 3, kind: input, activation: sigmoid}
    - {id: 4, kind: input, activation: sigmoid}
    - {id: 5, kind: output, activation: cosine}
    - {id: 6, kind: output, activation: sigmoid}
    - {id: 7, kind: output, activation: cosine}
    - {id: 8, kind: output, activation: sigmoid}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: -0.8297403423844871, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: 1.7566627257206409, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: -0.9665091640150638, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: -1.2379826944755241, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: 2.2656674863185833, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: 0.7621133862948095, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: -0.12906972634395242, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: -0.06410571569341247, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: -1.1144096019567746, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: 1.0278869256299477, enabled: true}
    - {innovation: 10, source: 0, target: 7, weight: 0.4992811173100018, enabled: true}
    - {innovation: 11, source: 1, target: 7, weight: 0.7589333566792803, enabled: true}
    - {innovation: 12, source: 2, target: 7, weight: 1.0230549249729264, enabled: true}
    - {innovation: 13, source: 3, target: 7, weight: 0.9141990862099574, enabled: true}
    - {innovation: 14, source: 4, target: 7, weight: 0.1349745924491479, enabled: true}
    - {innovation: 15, source: 0, target: 8, weight: -0.649532163399241, enabled: true}
    - {innovation: 16, source: 1, target: 8, weight: -0.020063464885867188, enabled: true}
    - {innovation: 17, source: 2, target: 8, weight: -0.26373592496823317, enabled: true}
    - {innovation: 18, source: 3, target: 8, weight: 0.3780238238126022, enabled: true}
    - {innovation: 19, source: 4, target: 8, weight: -1.9375630327124391, enabled: true}
