# checksum eefb44e563e95749
taugait_genome: 1
method: tau-zero
info:
  distance: 0.9915347747032628
  fitness: 5.0138959490499175
  fitness_distance: 9.997760874492688
  fitness_frequency: 5.0138959490499175
  generation: 91
  phi_0: 0
  phi_1: 0.9000000000000182
  phi_2: 1.0500000000000214
  phi_3: 0
  phi_4: 0
genome:
  id: 9142
  inputs: 5
  outputs: 4
  nodes:
    - {id: 0, kind: input, activation: gaussian}
    - {id: 1, kind: input, activation: cosine}
    - {id: 2, kind: input, activation: identity}
    - {id: 3, kind: input, activation: sine}
    - {id: 4, kind: input, activation: identity}
    - {id: 5, kind: output, activation: sigmoid}
    - {id: 6, kind: output, activation: sine}
    - {id: 7, kind: output, activation: cosine}
    - {id: 8, kind: output, activation: identity}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: -3.739138346732134, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: -1.3349438089814072, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: 0.25087110077055325, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: -1.2372376932635285, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: 1.423125332184209, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: -0.029051501425054083, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: 0.3257806316489318, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: 1.518417327205603, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: -2.1215705986964015, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: 5.304482132380377, enabled: true}
    - {innovation: 10, source: 0, target: 7, weight: 0.8254734130813209, enabled: true}
    - {innovation: 11, source: 1, target: 7, weight: -1.294047866467975, enabled: true}
    - {innovation: 12, source: 2, target: 7, weight: -0.09541511605808672, enabled: true}
    - {innovation: 13, source: 3, target: 7, weight: 0.6180358544410616, enabled: true}
    - {innovation: 14, source: 4, target: 7, weight: -2.3047949638459313, enabled: true}
    - {innovation: 15, source: 0, target: 8, weight: -0.12716333365507393, enabled: true}
    - {innovation: 16, source: 1, target: 8, weight: -0.7032930249667482, enabled: true}
    - {innovation: 17, source: 2, target: 8, weight: -0.24358383310880471, enabled: true}
    - {innovation: 18, source: 3, target: 8, weight: 1.872549482857394, enabled: true}
    - {innovation: 19, source: 4, target: 8, weight: -1.8689146898651041, enabled: true}
