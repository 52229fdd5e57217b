# Lateral structure at large size ratios: the r = 3 LNB box study (12, 20 and 30 d boxes, second
# seeds at 12 and 20 d), LNB layers at r = 2 and 2.5 and the SNB control at r = 3, each with the
# sphere positions dumped (dem.lateral_every) for the lateral maps and index. DEM only, archived
# beside the campaign's runs. Runs one scene's DEM and archives it:
#   snakemake results/validation/dem/box-r3-lnb-f0.50-b12/run.json --cores 1 \
#       --configfile workflow/config/dem_lateral.yaml --config dem_archive_only=False
scenes:
  - workflow/scenes/validation/lateral/*.yaml
replicas:
  box-r3-lnb-f0.50-b12-seed2: box-r3-lnb-f0.50-b12
  box-r3-lnb-f0.50-b20-seed2: box-r3-lnb-f0.50-b20
results: results/lateral
dem_archive: results/validation/dem
dem_archive_only: true
one_way: false
figure_times: 5
dem: {threads: 1, mpi: 1, mem_mb: 4000, runtime_min: 240}
