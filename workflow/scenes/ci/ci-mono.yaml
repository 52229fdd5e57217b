name: ci-mono
size_ratio: 1.0
f_large: 0.0
angle_deg: 25
layer_height: 12
initial: mixed
t_end: 20
output_every: 2
continuum: {cells: 40}
dem: {box: [5, 5], seed: 3}
