# Steady monodisperse layer for the rheology check (issue 5, part 1): bulk mu(I), phi(I), a.
# No diffusion dump (b): rerun with today's generator (770 flowing spheres, not the archived
# run's 825, so a thinner layer) this layer stopped at t = 136, 21 deg being near the angle
# at which a 20 d layer stops; the archived run, which kept flowing, is kept as it was.
name: mono-theta21
size_ratio: 1.0
f_large: 0.0
angle_deg: 21
layer_height: 20
initial: mixed
t_end: 300
output_every: 2
continuum: {cells: 100}
dem: {box: [6, 6], seed: 1}
