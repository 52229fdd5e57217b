# CI: tiny particle counts, the whole pipeline with real LAMMPS in a few minutes on 2 cores.
scenes:
  - workflow/scenes/ci/*.yaml
results: results
one_way: true
figure_times: 4
dem: {threads: 1, mpi: 1, mem_mb: 1000, runtime_min: 20}
