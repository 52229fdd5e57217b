# DEM box-size study (issue 13): the training scene, r = 1.5 LNB f_L^T 0.5, in a 20 d x 20 d
# box to t = 500 (the 10 d box is the archived training scene and its seed-2 replica, read to
# t = 500). DEM only: what the reduction of the box costs in accuracy, not a model test.
name: box-r1.5-lnb-f0.50-b20
size_ratio: 1.5
f_large: 0.5
angle_deg: 25
layer_height: 24
initial: lnb
t_end: 500
output_every: 2
dem:
  box: [20, 20]
  seed: 1
