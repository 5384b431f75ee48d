# checksum fnv1a64 bcf45c7b293eb10e
taugait_genome: 1
method: tau-zero
info:
  distance: 0.0027031746986735613
  fitness: 0.4468452684023243
  fitness_distance: 0.4468452684023243
  fitness_frequency: 2.0000000003933818
  generation: 41
  phi_0: 26.8
  phi_1: 19.7
  phi_2: 1.2
  phi_3: 11.7
  phi_4: 6
genome:
  id: 4187
  inputs: 5
  outputs: 4
  nodes:
    - {id: 0, kind: input, activation: sigmoid}
    - {id: 1, kind: input, activation: sigmoid}
    - {id: 2, kind: input, activation: cosine}
    - {id: 3, kind: input, activation: gaussian}
    - {id: 4, kind: input, activation: cosine}
    - {id: 5, kind: output, activation: sigmoid}
    - {id: 6, kind: output, activation: sigmoid}
    - {id: 7, kind: output, activation: sigmoid}
    - {id: 8, kind: output, activation: sigmoid}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: 0.9962271931582496, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: -1.1456187621266456, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: 1.2461975608223068, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: -0.5187222530445291, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: 0.18503424199242297, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: 0.9016382612579641, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: -0.22949752158364967, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: -0.6064649510522468, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: -0.6605325587789774, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: 1.955992343093624, enabled: true}
    - {innovation: 10, source: 0, target: 7, weight: 0.5643792001206727, enabled: true}
    - {innovation: 11, source: 1, target: 7, weight: 0.9350859672751213, enabled: true}
    - {innovation: 12, source: 2, target: 7, weight: 0.33036419693302427, enabled: true}
    - {innovation: 13, source: 3, target: 7, weight: -0.725191377472985, enabled: true}
    - {innovation: 14, source: 4, target: 7, weight: -0.6479250592946437, enabled: true}
    - {innovation: 15, source: 0, target: 8, weight: 0.21009905742210855, enabled: true}
    - {innovation: 16, source: 1, target: 8, weight: -2.297211862379274, enabled: true}
    - {innovation: 17, source: 2, target: 8, weight: -0.7116481900528391, enabled: true}
    - {innovation: 18, source: 3, target: 8, weight: -0.20582554952958793, enabled: true}
    - {innovation: 19, source: 4, target: 8, weight: 0.5617463873443733, enabled: true}
