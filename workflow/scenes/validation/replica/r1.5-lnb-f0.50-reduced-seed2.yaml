# Second DEM seed of the training scene r1.5-lnb-f0.50-reduced (issue 5): the seed-to-seed
# difference of its DEM profiles and ycom(t) is the DEM noise the report states, a stricter
# measure than the window-to-window scatter of one run. Same definition except name and seed.
name: r1.5-lnb-f0.50-reduced-seed2
size_ratio: 1.5
f_large: 0.5
angle_deg: 25
layer_height: 24
initial: lnb
t_end: 1000
output_every: 2
continuum: {cells: 200}
dem:
  box: [10, 10]
  seed: 2
