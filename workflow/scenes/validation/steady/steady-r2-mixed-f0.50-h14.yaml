# Steady state at r = 2.0 (issue 9): a thin layer that segregates from mixed and then holds
# still, so its steady f_L(y) fixes the ratio of segregation to diffusion. Sized with the
# calibrated model (steady within 0.01 h by t ~ 600 from mixed) and a margin of 2 to 3 times;
# heights dumped from t = 1200 for the mixture's vertical diffusivity in steady flow.
name: steady-r2-mixed-f0.50-h14
size_ratio: 2.0
f_large: 0.5
angle_deg: 25
layer_height: 14
initial: mixed
t_end: 2400
output_every: 2
continuum: {cells: 200}
dem:
  box: [10, 10]
  seed: 1
  diffusion_from: 1200
