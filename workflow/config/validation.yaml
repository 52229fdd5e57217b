# Validation campaign (issue 5): rheology check on steady monodisperse layers, then the
# paper's scenes in reduced boxes.
scenes:
  - workflow/scenes/validation/rheology/*.yaml
  - workflow/scenes/paper/reduced/*.yaml
  - workflow/scenes/validation/replica/*.yaml
  - workflow/scenes/validation/steady/*.yaml
replicas:  # second DEM seed of the training scene: the seed-to-seed DEM noise
  r1.5-lnb-f0.50-reduced-seed2: r1.5-lnb-f0.50-reduced
  r3-lnb-f0.50-reduced-seed2: r3-lnb-f0.50-reduced
# The box-size study (workflow/config/dem_box_size.yaml) measured what the reduced boxes cost
# in accuracy: its table widens the DEM noise of the validation by the finite-size error.
finite_size_table: results/box_study/validation/dem_box_size.csv
rheology:
  - workflow/scenes/validation/rheology/*.yaml
results: results
dem_archive: results/validation/dem
# Build from the committed DEM alone (hours of DEM are never started by surprise); a scene
# without an archived run is left out and named. --config dem_archive_only=False runs them.
dem_archive_only: true
one_way: true
figure_times: 5
dem: {threads: 1, mpi: 1, mem_mb: 2000, runtime_min: 120}
calibration:
  # Training spans r: the r = 1.5 transient fixes the rate, the steady states at r = 2 and 3
  # the ratio of segregation to diffusion. Every other mixture is held back; the form is chosen
  # by leave-one-out cross-validation within these three (calibrate.py), never on held-back scenes.
  training: [r1.5-lnb-f0.50-reduced, steady-r2-mixed-f0.50-h14, steady-r3-mixed-f0.50-h16]
  forms:
    paper: [c]
    asymmetric: [c, k]
    size_ratio: [c, q]
    packing_drag: [c, n_phi]
    surface_bounded: [c, ell]
    asymmetric+size_ratio: [c, k, q]
  # The rule this campaign was run with, fixed before its held-back scenes were seen. The next
  # campaign (new training scenes) is to use one_standard_error, set before it runs.
  selection: lowest
  measured_a: true
  measured_b: true
  max_evaluations: 40
