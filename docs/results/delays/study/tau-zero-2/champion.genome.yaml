# checksum fnv1a64 a9ef3926a35bd8fe
taugait_genome: 1
method: tau-zero
info:
  distance: 0.2656187174096962
  fitness: 1.8537729687345692
  fitness_distance: 1.8537729687345692
  fitness_frequency: 3.1798763649085653
  generation: 91
  phi_0: 2.4000000000000488
  phi_1: 2.4000000000000488
  phi_2: 2.3500000000000476
  phi_3: 2.3500000000000476
  phi_4: 2.4000000000000488
genome:
  id: 9194
  inputs: 5
  outputs: 4
  nodes:
    - {id: 0, kind: input, activation: sigmoid}
    - {id: 1, kind: input, activation: sigmoid}
    - {id: 2, kind: input, activation: sine}
    - {id: 3, kind: input, activation: gaussian}
    - {id: 4, kind: input, activation: sigmoid}
    - {id: 5, kind: output, activation: sigmoid}
    - {id: 6, kind: output, activation: sine}
    - {id: 7, kind: output, activation: sigmoid}
    - {id: 8, kind: output, activation: sigmoid}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: -0.41639732930064244, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: -1.1294116589184224, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: 0.14949972641851772, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: -0.4800238677670493, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: -1.862491929839575, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: -0.052596789047701265, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: -0.021553218224257875, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: -0.5829227664470591, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: -0.5065391818845968, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: -0.4182954739145146, enabled: true}
    - {innovation: 10, source: 0, target: 7, weight: 1.9128233204166785, enabled: true}
    - {innovation: 11, source: 1, target: 7, weight: -0.14709085315439624, enabled: true}
    - {innovation: 12, source: 2, target: 7, weight: 0.7754599228370773, enabled: true}
    - {innovation: 13, source: 3, target: 7, weight: -1.3221158634646153, enabled: true}
    - {innovation: 14, source: 4, target: 7, weight: 0.5960573641475779, enabled: true}
    - {innovation: 15, source: 0, target: 8, weight: -0.14570942027576328, enabled: true}
    - {innovation: 16, source: 1, target: 8, weight: -0.2498348470624543, enabled: true}
    - {innovation: 17, source: 2, target: 8, weight: 0.20995276747686276, enabled: true}
    - {innovation: 18, source: 3, target: 8, weight: 0.2784275820220127, enabled: true}
    - {innovation: 19, source: 4, target: 8, weight: 0.9902042335510934, enabled: true}
