size_ratio: 2.75
f_large: 0.75
angle_deg: 25
layer_height: 16
initial: lnb
t_end: 2400
output_every: 2
dem:
  box:
  - 12
  - 12
  seed: 2
  diffusion_from: 1800
  neighbor: multi
