# The paper's scenes in reduced boxes: each DEM run under an hour on 2 cores.
scenes:
  - workflow/scenes/paper/reduced/*.yaml
results: results
# DEM already run (the validation campaign's archive) is read, not rerun, while a scene's DEM
# definition is unchanged; the scenes not archived yet run their DEM.
dem_archive: results/validation/dem
one_way: true
figure_times: 5
dem: {threads: 1, mpi: 2, mem_mb: 2000, runtime_min: 120}
