# A what-if sweep beside the paper's reference case, model only (no DEM, no LAMMPS): 36 scenes
# of workflow/sweeps/example.yaml, about a minute on 2 cores; results/sweeps/example/.
scenes:
  - workflow/scenes/default/r1.5-lnb-f0.50-model.yaml
sweeps:
  - workflow/sweeps/example.yaml
