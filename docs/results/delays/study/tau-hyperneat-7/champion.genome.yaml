# checksum fnv1a64 1007b0c59b1ce249
taugait_genome: 1
method: tau-hyperneat
info:
  distance: 1.1400048244949563
  fitness: 10
  fitness_distance: 10
  fitness_frequency: 10
  generation: 4
  phi_0: 1.2
  phi_1: 1.3000000000000262
  phi_2: 1.2
  phi_3: 1.2
  phi_4: 1.2
genome:
  id: 495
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
    - {innovation: 0, source: 0, target: 5, weight: -0.7154724532022283, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: 0.16842772207783496, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: 0.9758396148832427, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: -0.7934105579718683, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: 0.8143682691901567, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: 0.6906561795117242, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: 0.33573602144350434, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: -0.46200827307246034, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: -0.22388090670642313, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: 0.5577990835891088, enabled: true}
    - {innovation: 10, source: 0, target: 7, weight: 0.7171292555476915, enabled: true}
    - {innovation: 11, source: 1, target: 7, weight: -0.1537456569883454, enabled: true}
    - {innovation: 12, source: 2, target: 7, weight: -0.2271358270439935, enabled: true}
    - {innovation: 13, source: 3, target: 7, weight: 0.8566324555610094, enabled: true}
    - {innovation: 14, source: 4, target: 7, weight: -0.49006654293808993, enabled: true}
    - {innovation: 15, source: 0, target: 8, weight: 0.43560668565919286, enabled: true}
    - {innovation: 16, source: 1, target: 8, weight: -0.9077020431041463, enabled: true}
    - {innovation: 17, source: 2, target: 8, weight: -0.751475455661905, enabled: true}
    - {innovation: 18, source: 3, target: 8, weight: 0.5782808221459098, enabled: true}
    - {innovation: 19, source: 4, target: 8, weight: -0.5638762465532483, enabled: true}
