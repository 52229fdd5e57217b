# The paper's scenes in tiny boxes: a smoke test of every arrangement and size ratio.
scenes:
  - workflow/scenes/paper/tiny/*.yaml
results: results
one_way: true
figure_times: 4
dem: {threads: 1, mpi: 1, mem_mb: 1000, runtime_min: 30}
