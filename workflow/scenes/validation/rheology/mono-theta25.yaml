# Steady monodisperse layer for the rheology check (issue 5, part 1): bulk mu(I), phi(I), a, b.
name: mono-theta25
size_ratio: 1.0
f_large: 0.0
angle_deg: 25
layer_height: 20
initial: mixed
t_end: 300
output_every: 2
continuum: {cells: 100}
dem: {box: [6, 6], seed: 1, diffusion_from: 150}  # heights dumped from t = 150 (steady) for b
