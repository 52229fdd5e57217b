size_ratio: 3.0
f_large: 0.5
angle_deg: 25
layer_height: 36
initial: snb
t_end: 300
output_every: 2
dem:
  box:
  - 12
  - 12
  seed: 1
  neighbor: multi
  lateral_every: 1
