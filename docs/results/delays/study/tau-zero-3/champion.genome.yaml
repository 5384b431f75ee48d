# checksum fnv1a64 98e8da490f41e802
taugait_genome: 1
method: tau-zero
info:
  distance: 0.19675085126743008
  fitness: 0.988774031652978
  fitness_distance: 1.3315003096216558
  fitness_frequency: 0.988774031652978
  generation: 5
  phi_0: 2.8
  phi_1: 2.9500000000000313
  phi_2: 2.8
  phi_3: 2.8
  phi_4: 2.8
genome:
  id: 599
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
    - {innovation: 0, source: 0, target: 5, weight: -0.4360303938260477, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: 0.43863486204406277, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: -0.20600403928802447, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: -0.1158861740494912, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: -0.07968993057878193, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: -0.1882226623953207, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: -0.4538151648796309, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: 0.4475170214805486, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: 0.7264260071917235, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: 1.2617498779847431, enabled: true}
    - {innovation: 10, source: 0, target: 7, weight: -0.9366238175717327, enabled: true}
    - {innovation: 11, source: 1, target: 7, weight: -0.3898393259027805, enabled: true}
    - {innovation: 12, source: 2, target: 7, weight: -0.8100089383152849, enabled: true}
    - {innovation: 13, source: 3, target: 7, weight: 0.6092330044119395, enabled: true}
    - {innovation: 14, source: 4, target: 7, weight: -0.7663040452671481, enabled: true}
    - {innovation: 15, source: 0, target: 8, weight: -0.011744074200336962, enabled: true}
    - {innovation: 16, source: 1, target: 8, weight: 1.2345910570550944, enabled: true}
    - {innovation: 17, source: 2, target: 8, weight: 0.07800604677553813, enabled: true}
    - {innovation: 18, source: 3, target: 8, weight: -0.7998414044489781, enabled: true}
    - {innovation: 19, source: 4, target: 8, weight: 2.267725154933235, enabled: true}
