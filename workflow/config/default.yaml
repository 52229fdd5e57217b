# The small embedded default: `snakemake --cores 2` runs these end to end (DEM included) in minutes,
# the model on the calibrated closure set (the scenes' `closures: calibrated`: continuum/README.md).
scenes:
  - workflow/scenes/default/*.yaml
results: results
one_way: true
figure_times: 5
dem: {threads: 1, mpi: 1, mem_mb: 1000, runtime_min: 60}
