# The paper's reference mixture (r = 1.5, half large, large near base) in a small box and a
# short run: early segregation, DEM against the two-way and one-way coupled model.
name: r1.5-lnb-f0.50-small
size_ratio: 1.5
f_large: 0.5
angle_deg: 25
layer_height: 14
initial: lnb
t_end: 200
output_every: 2
# the model's closure values: the project's calibration on its own DEM (the default; `paper`
# gives the paper's values with the placeholders a = 0, b = 0.04, c = 3, k = 0): continuum/README.md
closures: calibrated
continuum: {cells: 100}
dem: {box: [7, 7], seed: 1}
