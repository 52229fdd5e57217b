size_ratio: 2.0
f_large: 0.5
angle_deg: 25
layer_height: 14
initial: mixed
t_end: 2400
output_every: 2
dem:
  box:
  - 10
  - 10
  seed: 1
  diffusion_from: 1200
