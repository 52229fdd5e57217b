size_ratio: 1.0
f_large: 0.0
angle_deg: 27
layer_height: 20
initial: mixed
t_end: 300
output_every: 2
dem:
  box:
  - 6
  - 6
  seed: 1
  diffusion_from: 150
