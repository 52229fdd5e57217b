size_ratio: 2.25
f_large: 0.25
angle_deg: 25
layer_height: 14
initial: lnb
t_end: 1400
output_every: 2
dem:
  box:
  - 12
  - 12
  seed: 1
  diffusion_from: 900
  neighbor: multi
