# checksum fnv1a64 c8463facf29736d0
taugait_genome: 1
method: tau-zero
info:
  distance: 1.2699590065512314
  fitness: 10
  fitness_distance: 10
  fitness_frequency: 10
  generation: 4
  phi_0: 1.4000000000000283
  phi_1: 1.4000000000000283
  phi_2: 1.3000000000000262
  phi_3: 1.3000000000000262
  phi_4: 1.3000000000000262
genome:
  id: 401
  inputs: 5
  outputs: 4
  nodes:
    - {id: 0, kind: input, activation: cosine}
    - {id: 1, kind: input, activation: sigmoid}
    - {id: 2, kind: input, activation: sigmoid}
    - {id: 3, kind: input, activation: sigmoid}
    - {id: 4, kind: input, activation: sigmoid}
    - {id: 5, kind: output, activation: cosine}
    - {id: 6, kind: output, activation: sigmoid}
    - {id: 7, kind: output, activation: sigmoid}
    - {id: 8, kind: output, activation: sigmoid}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: -0.7089018401009164, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: 1.3571249398762812, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: 0.6275337470761704, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: 0.44499432317088905, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: -0.03497570011353483, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: -0.010925050962390381, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: -0.5495990838566327, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: 0.8632597969468812, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: 0.13123021689491177, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: 0.600798332506701, enabled: true}
    - {innovation: 10, source: 0, target: 7, weight: 0.18017792383392806, enabled: true}
    - {innovation: 11, source: 1, target: 7, weight: 1.0631980387113358, enabled: true}
    - {innovation: 12, source: 2, target: 7, weight: 1.2293397402377098, enabled: true}
    - {innovation: 13, source: 3, target: 7, weight: 0.004906961613464711, enabled: true}
    - {innovation: 14, source: 4, target: 7, weight: -0.1945899461707413, enabled: true}
    - {innovation: 15, source: 0, target: 8, weight: -0.004612201133289501, enabled: true}
    - {innovation: 16, source: 1, target: 8, weight: 0.045358532828007725, enabled: true}
    - {innovation: 17, source: 2, target: 8, weight: 0.034328396270502215, enabled: true}
    - {innovation: 18, source: 3, target: 8, weight: -0.047357268784256334, enabled: true}
    - {innovation: 19, source: 4, target: 8, weight: 0.14526061268312307, enabled: true}
