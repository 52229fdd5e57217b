name: ci-model-only
size_ratio: 2.0
f_large: 0.5
angle_deg: 25
layer_height: 12
initial: LSLS
t_end: 200
output_every: 10
continuum: {cells: 48}
