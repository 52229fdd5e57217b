# Second DEM seed of steady-r2.75-lnb-f0.75-h16 (issue 9): the seed-to-seed DEM noise of a
# large-rich layer between r = 1.5 and 3, where it was borrowed from the nearest measured pair.
# Same definition except name and seed.
name: steady-r2.75-lnb-f0.75-h16-seed2
size_ratio: 2.75
f_large: 0.75
angle_deg: 25
layer_height: 16
initial: lnb
t_end: 2400
output_every: 2
continuum: {cells: 200}
dem:
  box: [12, 12]
  seed: 2
  diffusion_from: 1800
  neighbor: multi
