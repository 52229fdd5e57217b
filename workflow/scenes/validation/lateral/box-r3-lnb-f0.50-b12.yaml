# Box-size study at r = 3 (lateral structure): the held-back r3-lnb-f0.50-reduced layer (36 d,
# LNB, f_L^T 0.5) in a 12 d x 12 d box (4 large diameters) to t = 300, with the
# sphere positions dumped every time unit for the lateral-structure maps and index. DEM only.
name: box-r3-lnb-f0.50-b12
size_ratio: 3.0
f_large: 0.5
angle_deg: 25
layer_height: 36
initial: lnb
t_end: 300
output_every: 2
dem:
  box: [12, 12]
  seed: 1
  neighbor: multi
  lateral_every: 1
