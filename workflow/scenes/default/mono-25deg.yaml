# Monodisperse layer at 25 deg: DEM against the steady Bagnold profile of the mu(I) model.
name: mono-25deg
size_ratio: 1.0
f_large: 0.0
angle_deg: 25
layer_height: 14
initial: mixed
t_end: 200
output_every: 2
# the model's closure values: the project's calibration on its own DEM (the default; `paper`
# gives the paper's values with the placeholders a = 0, b = 0.04, c = 3, k = 0): continuum/README.md
closures: calibrated
continuum: {cells: 100}
dem: {box: [7, 7], seed: 1}
