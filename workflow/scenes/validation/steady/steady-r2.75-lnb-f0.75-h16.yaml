# Training scene of the second calibration campaign (issue 9): a thin large-rich layer at
# r = 2.75 that starts large-near-base, so its transient holds the early percolation of small
# spheres into a large-rich layer and its end the steady profile off f_L^T = 0.5, where the
# first campaign's three training scenes say nothing about the asymmetry of the flux. Not a
# paper mixture, so every paper scene at r = 2.5 and 3 stays held back in mixture as well as in
# scene. Sized with the first campaign's calibrated model (steady within 0.005 h by t ~ 1590)
# so that the last two steady-state windows (240 each) start after it; heights dumped from
# t = 1800 for the mixture's vertical diffusivity in steady flow.
name: steady-r2.75-lnb-f0.75-h16
size_ratio: 2.75
f_large: 0.75
angle_deg: 25
layer_height: 16
initial: lnb
t_end: 2400
output_every: 2
continuum: {cells: 200}
dem:
  box: [12, 12]
  seed: 1
  diffusion_from: 1800
  neighbor: multi
