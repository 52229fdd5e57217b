# Steady state at r = 3.0 (issue 9): a thin layer that segregates from mixed and then holds
# still, so its steady f_L(y) fixes the ratio of segregation to diffusion. Sized with the
# calibrated model (steady within 0.01 h by t ~ 680 from mixed) and a margin of 2 to 3 times;
# heights dumped from t = 1000 for the mixture's vertical diffusivity in steady flow.
name: steady-r3-mixed-f0.50-h16
size_ratio: 3.0
f_large: 0.5
angle_deg: 25
layer_height: 16
initial: mixed
t_end: 2000
output_every: 2
continuum: {cells: 200}
dem:
  box: [12, 12]
  seed: 1
  diffusion_from: 1000
