size_ratio: 1.5
f_large: 0.5
angle_deg: 25
layer_height: 25
initial: LSL
t_end: 1000
output_every: 2
dem:
  box:
  - 10
  - 10
  seed: 1
