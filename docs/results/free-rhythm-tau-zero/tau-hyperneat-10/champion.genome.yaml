# checksum bdbc9897665a13e2
taugait_genome: 1
method: tau-hyperneat
info:
  distance: 1.9622981045228056
  fitness: 9.178411787072054
  fitness_distance: 10
  fitness_frequency: 9.178411787072054
  generation: 49
  phi_0: 1.0500000000000211
  phi_1: 1.1500000000000232
  phi_2: 1.4000000000000283
  phi_3: 1.2000000000000242
  phi_4: 0.6000000000000122
genome:
  id: 4904
  inputs: 5
  outputs: 4
  nodes:
    - {id: 0, kind: input, activation: sine}
    - {id: 1, kind: input, activation: sine}
    - {id: 2, kind: input, activation: sigmoid}
    - {id: 3, kind: input, activation: cosine}
    - {id: 4, kind: input, activation: gaussian}
    - {id: 5, kind: output, activation: gaussian}
    - {id: 6, kind: output, activation: cosine}
    - {id: 7, kind: output, activation: sine}
    - {id: 8, kind: output, activation: cosine}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: 0.12171724854254606, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: 3.5633453663617223, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: -1.3416850195182253, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: 0.21974475678489042, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: -0.050364609863609244, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: 2.1174606538540557, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: -2.1332857534791905, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: 0.4607326693089873, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: 0.17927052821070427, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: -0.6702527211711329, enabled: true}
    - {innovation: 10, source: 0, target: 7, weight: -0.5223783628318348, enabled: true}
    - {innovation: 11, source: 1, target: 7, weight: -0.06523023101335507, enabled: true}
    - {innovation: 12, source: 2, target: 7, weight: 0.5046270539028286, enabled: true}
    - {innovation: 13, source: 3, target: 7, weight: 1.6047744038625742, enabled: true}
    - {innovation: 14, source: 4, target: 7, weight: 0.9533640843409029, enabled: true}
    - {innovation: 15, source: 0, target: 8, weight: -0.9676506921916189, enabled: true}
    - {innovation: 16, source: 1, target: 8, weight: -0.9057375325714521, enabled: true}
    - {innovation: 17, source: 2, target: 8, weight: 3.9005041256561217, enabled: true}
    - {innovation: 18, source: 3, target: 8, weight: 0.556698421290917, enabled: true}
    - {innovation: 19, source: 4, target: 8, weight: 0.12216965928979114, enabled: true}
