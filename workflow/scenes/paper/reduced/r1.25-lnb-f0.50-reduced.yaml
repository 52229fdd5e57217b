# written by workflow/scripts/make_paper_scenes.py; edit there
name: r1.25-lnb-f0.50-reduced
size_ratio: 1.25
f_large: 0.5
angle_deg: 25
layer_height: 24
initial: lnb
t_end: 1000
output_every: 2
continuum: {cells: 200}
params: {a0: -0.03, a1: -0.025}
dem:
  box: [10, 10]
  seed: 1
