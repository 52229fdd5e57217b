size_ratio: 1.5
f_large: 0.5
angle_deg: 25
layer_height: 24
initial: lnb
t_end: 500
output_every: 2
dem:
  box:
  - 20
  - 20
  seed: 1
