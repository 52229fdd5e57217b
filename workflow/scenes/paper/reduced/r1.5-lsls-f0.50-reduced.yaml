# written by workflow/scripts/make_paper_scenes.py; edit there
name: r1.5-lsls-f0.50-reduced
size_ratio: 1.5
f_large: 0.5
angle_deg: 25
layer_height: 24
initial: LSLS
t_end: 1000
output_every: 2
continuum: {cells: 200}
dem:
  box: [10, 10]
  seed: 1
