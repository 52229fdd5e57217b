# Second DEM seed of r3-lnb-f0.50-reduced (issue 9): the seed-to-seed DEM noise at r = 3, where
# it is largest. Same definition except name and seed.
name: r3-lnb-f0.50-reduced-seed2
size_ratio: 3.0
f_large: 0.5
angle_deg: 25
layer_height: 36
initial: lnb
t_end: 1000
output_every: 2
continuum: {cells: 200}
dem:
  box: [12, 12]
  seed: 2
