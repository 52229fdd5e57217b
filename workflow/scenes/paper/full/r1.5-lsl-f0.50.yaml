# written by workflow/scripts/make_paper_scenes.py; edit there
name: r1.5-lsl-f0.50
size_ratio: 1.5
f_large: 0.5
angle_deg: 25
layer_height: 25
initial: LSL
t_end: 6000
output_every: 2
continuum: {cells: 200}
dem:
  box: [20, 20]
  seed: 1
