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
  training: [r1.5-lnb-f0.50-reduced]  # one training scene: every other mixture is held back
  fit: [c]
  measured_a: true
  measured_b: true
  max_evaluations: 60
