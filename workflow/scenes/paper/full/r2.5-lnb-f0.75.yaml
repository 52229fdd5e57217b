# written by workflow/scripts/make_paper_scenes.py; edit there
name: r2.5-lnb-f0.75
size_ratio: 2.5
f_large: 0.75
angle_deg: 25
layer_height: 32
initial: lnb
t_end: 6000
output_every: 2
continuum: {cells: 200}
dem:
  box: [20, 20]
  seed: 1
