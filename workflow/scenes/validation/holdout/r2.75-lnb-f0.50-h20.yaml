# Held back from both calibration campaigns (issue 9): its DEM was run after the second
# campaign's form and constants were fixed and committed, so neither campaign's choices, nor
# ours in designing them, ever saw it. An LNB transient between the paper's mixtures (r = 2.75,
# f_L^T = 0.50, 20 d, to t = 1000), in the regime where both campaigns miss: small spheres
# percolating into a large layer at r >= 2.
name: r2.75-lnb-f0.50-h20
size_ratio: 2.75
f_large: 0.5
angle_deg: 25
layer_height: 20
initial: lnb
t_end: 1000
output_every: 2
continuum: {cells: 200}
dem:
  box: [12, 12]
  seed: 1
  neighbor: multi
