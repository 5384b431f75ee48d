# checksum fnv1a64 7ba0f2895aafaa5b
taugait_genome: 1
method: tau-fixed
info:
  distance: 1.0400550183289659
  fitness: 10
  fitness_distance: 10
  fitness_frequency: 10
  generation: 14
  phi_0: 1.8000000000000367
  phi_1: 1.8000000000000367
  phi_2: 1.8000000000000367
  phi_3: 1.2000000000000244
  phi_4: 1.2000000000000244
genome:
  id: 1402
  inputs: 5
  outputs: 4
  nodes:
    - {id: 0, kind: input, activation: identity}
    - {id: 1, kind: input, activation: sigmoid}
    - {id: 2, kind: input, activation: sigmoid}
    - {id: 3, kind: input, activation: gaussian}
    - {id: 4, kind: input, activation: gaussian}
    - {id: 5, kind: output, activation: sigmoid}
    - {id: 6, kind: output, activation: sigmoid}
    - {id: 7, kind: output, activation: sigmoid}
    - {id: 8, kind: output, activation: cosine}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: 0.7878223774726145, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: -0.30797504489292615, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: 0.9506862324855887, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: -0.22644321879529167, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: 1.2419741031651488, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: 0.47354990059259344, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: 0.787472851464386, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: -0.282995164016682, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: -1.8242483884006115, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: 0.18216287993587454, enabled: true}
    - {innovation: 10, source: 0, target: 7, weight: 0.22286152846455615, enabled: true}
    - {innovation: 11, source: 1, target: 7, weight: -0.2950300874597852, enabled: true}
    - {innovation: 12, source: 2, target: 7, weight: -0.9628919933726592, enabled: true}
    - {innovation: 13, source: 3, target: 7, weight: -3.286986266891111, enabled: true}
    - {innovation: 14, source: 4, target: 7, weight: 1.6027608019740969, enabled: true}
    - {innovation: 15, source: 0, target: 8, weight: -0.6787001454623576, enabled: true}
    - {innovation: 16, source: 1, target: 8, weight: -0.5716899370622579, enabled: true}
    - {innovation: 17, source: 2, target: 8, weight: 0.005386322769647345, enabled: true}
    - {innovation: 18, source: 3, target: 8, weight: -0.41223584627965937, enabled: true}
    - {innovation: 19, source: 4, target: 8, weight: 1.612646493120186, enabled: true}
