# checksum fnv1a64 12bbf6e418aa5d61
taugait_genome: 1
method: hyperneat-leaky
info:
  distance: 1.0242090124064755
  fitness: 10
  fitness_distance: 10
  fitness_frequency: 10
  generation: 20
  phi_0: 1.7000000000000344
  phi_1: 1.7000000000000344
  phi_2: 1.8000000000000365
  phi_3: 1.8000000000000365
  phi_4: 1.7000000000000344
genome:
  id: 2019
  inputs: 5
  outputs: 2
  nodes:
    - {id: 0, kind: input, activation: sigmoid}
    - {id: 1, kind: input, activation: sigmoid}
    - {id: 2, kind: input, activation: sigmoid}
    - {id: 3, kind: input, activation: sine}
    - {id: 4, kind: input, activation: gaussian}
    - {id: 5, kind: output, activation: sigmoid}
    - {id: 6, kind: output, activation: identity}
    - {id: 7, kind: hidden, activation: sine}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: 1.7287757961213237, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: 0.37975248927344746, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: 1.3590817444132526, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: -0.11392677580421182, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: -1.9052221133079028, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: -0.18396204196090832, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: -0.25277410941527856, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: -0.09950352833431708, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: -0.7897086872642483, enabled: false}
    - {innovation: 9, source: 4, target: 6, weight: -3.277402082927673, enabled: true}
    - {innovation: 10, source: 3, target: 7, weight: 0.6269827468546658, enabled: true}
    - {innovation: 11, source: 7, target: 6, weight: -0.654500831666248, enabled: true}
