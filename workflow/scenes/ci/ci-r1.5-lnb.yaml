name: ci-r1.5-lnb
size_ratio: 1.5
f_large: 0.5
angle_deg: 25
layer_height: 12
initial: lnb
t_end: 20
output_every: 2
continuum: {cells: 40}
dem: {box: [5, 5], seed: 3}
