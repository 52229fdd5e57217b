# Lateral structure: the r2-lnb-f0.50-reduced layer, r = 2 LNB (28 d, f_L^T 0.5) in a 10 d x 10 d
# box to t = 300; sphere positions dumped every time unit for the maps and index. DEM only.
name: lateral-r2-lnb-f0.50-b10
size_ratio: 2.0
f_large: 0.5
angle_deg: 25
layer_height: 28
initial: lnb
t_end: 300
output_every: 2
dem:
  box: [10, 10]
  seed: 1
  neighbor: multi
  lateral_every: 1
