# What leg filtering does to the trajectories: the four study worlds, every route, two repeats
# (simulation seeds 11 + route and 1011 + route, map seeds 0 and 1): 32 trials, each mapped by
# rbpf and fused with legs.enabled false and true. About 6 minutes on two cores.
#   contextslam study eval/studies/legs.yaml -o out/legs --jobs 2
version: 1
worlds:
  - {file: ../worlds/mixed.yaml, seed: 11}
  - {file: ../worlds/dead-ends.yaml, seed: 11}
  - {file: ../worlds/loops.yaml, seed: 11}
  - {file: ../worlds/circles.yaml, seed: 11}
repeats: 2
map_seed: 0
variants:
  rbpf: {method: rbpf}
  fused: {method: fused}
  rbpf-legs: {method: rbpf, set: {legs.enabled: true}}
  fused-legs: {method: fused, set: {legs.enabled: true}}
