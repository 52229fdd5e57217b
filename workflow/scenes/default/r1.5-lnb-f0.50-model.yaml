# The paper's reference case, model only (no DEM): r = 1.5, half large, LNB, 24 d, to t = 6000.
name: r1.5-lnb-f0.50-model
size_ratio: 1.5
f_large: 0.5
angle_deg: 25
layer_height: 24
initial: lnb
t_end: 6000
output_every: 20
# the model's closure values: the project's calibration on its own DEM (the default; `paper`
# gives the paper's values with the placeholders a = 0, b = 0.04, c = 3, k = 0): continuum/README.md
closures: calibrated
continuum: {cells: 200}
