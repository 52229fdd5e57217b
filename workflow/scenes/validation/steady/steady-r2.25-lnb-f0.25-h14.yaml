# Training scene of the second calibration campaign (issue 9): a thin small-rich layer at
# r = 2.25 that starts large-near-base: the other side of the flux's asymmetry from
# steady-r2.75-lnb-f0.75-h16, at a size ratio between the first campaign's training scenes and
# not a paper mixture. Sized with the first campaign's calibrated model (steady within 0.005 h
# by t ~ 600) so that the last two steady-state windows (140 each) start after it, with margin;
# heights dumped from t = 900 for the mixture's vertical diffusivity in steady flow.
name: steady-r2.25-lnb-f0.25-h14
size_ratio: 2.25
f_large: 0.25
angle_deg: 25
layer_height: 14
initial: lnb
t_end: 1400
output_every: 2
continuum: {cells: 200}
dem:
  box: [12, 12]
  seed: 1
  diffusion_from: 900
  neighbor: multi
