# The paper's scenes at full size (20 d x 20 d boxes, t = 6000): for a cluster (profiles/slurm).
scenes:
  - workflow/scenes/paper/full/*.yaml
results: results
one_way: true
figure_times: 6
dem: {threads: 1, mpi: 8, mem_mb: 4000, runtime_min: 2880}
