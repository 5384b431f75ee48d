# checksum fnv1a64 b54c89ea23e924c2
taugait_genome: 1
method: tau-hyperneat
info:
  distance: 1.074828506393559
  fitness: 10
  fitness_distance: 10
  fitness_frequency: 10
  generation: 17
  phi_0: 1.7000000000000184
  phi_1: 1.8000000000000365
  phi_2: 1.6
  phi_3: 1.8000000000000365
  phi_4: 1.8000000000000365
genome:
  id: 1748
  inputs: 5
  outputs: 4
  nodes:
    - {id: 0, kind: input, activation: sigmoid}
    - {id: 1, kind: input, activation: identity}
    - {id: 2, kind: input, activation: sine}
    - {id: 3, kind: input, activation: sigmoid}
    - {id: 4, kind: input, activation: sigmoid}
    - {id: 5, kind: output, activation: identity}
    - {id: 6, kind: output, activation: cosine}
    - {id: 7, kind: output, activation: sigmoid}
    - {id: 8, kind: output, activation: cosine}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: -0.9154657895462626, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: 0.5310695821487714, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: -0.8249705041843545, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: 0.5228986127380746, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: -0.6435065849238308, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: -0.2059646308981967, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: -0.17448529737926954, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: -1.1482695345206269, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: 0.9819945436781388, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: -0.04667696375603411, enabled: true}
    - {innovation: 10, source: 0, target: 7, weight: -0.776723571533314, enabled: true}
    - {innovation: 11, source: 1, target: 7, weight: 0.45606106979403904, enabled: true}
    - {innovation: 12, source: 2, target: 7, weight: -1.412162049676183, enabled: true}
    - {innovation: 13, source: 3, target: 7, weight: 2.4232273856844775, enabled: true}
    - {innovation: 14, source: 4, target: 7, weight: 1.0817070000390294, enabled: true}
    - {innovation: 15, source: 0, target: 8, weight: -0.10198433984684341, enabled: true}
    - {innovation: 16, source: 1, target: 8, weight: -3.031245482092491, enabled: true}
    - {innovation: 17, source: 2, target: 8, weight: 0.39220902768421984, enabled: true}
    - {innovation: 18, source: 3, target: 8, weight: 0.2234843696963083, enabled: true}
    - {innovation: 19, source: 4, target: 8, weight: -0.2744744370930291, enabled: true}
