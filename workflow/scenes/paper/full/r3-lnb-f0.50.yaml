# written by workflow/scripts/make_paper_scenes.py; edit there
name: r3-lnb-f0.50
size_ratio: 3.0
f_large: 0.5
angle_deg: 25
layer_height: 36
initial: lnb
t_end: 6000
output_every: 2
continuum: {cells: 200}
dem:
  box: [20, 20]
  seed: 1
