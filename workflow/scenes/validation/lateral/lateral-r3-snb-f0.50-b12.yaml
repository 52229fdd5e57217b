# Lateral structure, the control of the r = 3 LNB box study: the same 36 d layer (f_L^T 0.5)
# started small-near-base, whose interface should stay flat, in a 12 d x 12 d box to t = 300;
# sphere positions dumped every time unit for the maps and index. DEM only.
name: lateral-r3-snb-f0.50-b12
size_ratio: 3.0
f_large: 0.5
angle_deg: 25
layer_height: 36
initial: snb
t_end: 300
output_every: 2
dem:
  box: [12, 12]
  seed: 1
  neighbor: multi
  lateral_every: 1
