# Lateral structure: the r2.5-lnb-f0.50-reduced layer, r = 2.5 LNB (32 d, f_L^T 0.5) in a 12 d x 12 d
# box to t = 300; sphere positions dumped every time unit for the maps and index. DEM only.
name: lateral-r2.5-lnb-f0.50-b12
size_ratio: 2.5
f_large: 0.5
angle_deg: 25
layer_height: 32
initial: lnb
t_end: 300
output_every: 2
dem:
  box: [12, 12]
  seed: 1
  neighbor: multi
  lateral_every: 1
