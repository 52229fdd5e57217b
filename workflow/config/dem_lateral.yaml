# Lateral structure at large size ratios: the r = 3 LNB box study (12, 20 and 30 d boxes, second
# seeds at 12 and 20 d), LNB layers at r = 2 and 2.5 and the SNB control at r = 3, each with the
# sphere positions dumped (dem.lateral_every) for the lateral maps and index. DEM only, archived
# beside the campaign's runs. Runs one scene's DEM and archives it:
#   snakemake archive --cores 2 \
#       --configfile workflow/config/dem_lateral.yaml --config dem_archive_only=False
scenes:
  - workflow/scenes/validation/lateral/*.yaml
replicas:
  box-r3-lnb-f0.50-b12-seed2: box-r3-lnb-f0.50-b12
  box-r3-lnb-f0.50-b20-seed2: box-r3-lnb-f0.50-b20
box_study:  # rule dem_box_size: results/box_study/r3/validation/dem_box_size.csv and .png, from the archive
  boxes:
    box-r3-lnb-f0.50-b12: 12
    box-r3-lnb-f0.50-b20: 20
    box-r3-lnb-f0.50-b30: 30
  reference: box-r3-lnb-f0.50-b30
  t_max: 300
lateral_study: true  # rule lateral_study: results/box_study/r3/validation/lateral_study.csv
results: results/box_study/r3  # beside the r = 1.5 study (results/box_study/validation)
dem_archive: results/validation/dem
dem_archive_only: true
one_way: false
figure_times: 5
dem: {threads: 1, mpi: 1, mem_mb: 4000, runtime_min: 240}
