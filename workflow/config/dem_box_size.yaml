# DEM box-size study (issue 13): the training scene (r = 1.5 LNB f_L^T 0.5) at box sizes 6 to
# 20 d, DEM only, archived beside the campaign's runs. The 10 d box is the archived training
# scene and its replica (workflow/config/validation.yaml). Runs one scene's DEM and archives it:
#   snakemake results/validation/dem/box-r1.5-lnb-f0.50-b06/run.json --cores 1 \
#       --configfile workflow/config/dem_box_size.yaml --config dem_archive_only=False
scenes:
  - workflow/scenes/validation/box/*.yaml
  - workflow/scenes/paper/reduced/r1.5-lnb-f0.50-reduced.yaml
  - workflow/scenes/validation/replica/r1.5-lnb-f0.50-reduced-seed2.yaml
replicas:  # the seed-to-seed noise at the 6, 8 and 10 d boxes
  box-r1.5-lnb-f0.50-b06-seed2: box-r1.5-lnb-f0.50-b06
  box-r1.5-lnb-f0.50-b08-seed2: box-r1.5-lnb-f0.50-b08
  r1.5-lnb-f0.50-reduced-seed2: r1.5-lnb-f0.50-reduced
box_study:  # rule dem_box_size: results/box_study/validation/dem_box_size.csv and .png, from the archive
  boxes:
    box-r1.5-lnb-f0.50-b06: 6
    box-r1.5-lnb-f0.50-b08: 8
    r1.5-lnb-f0.50-reduced: 10
    box-r1.5-lnb-f0.50-b14: 14
    box-r1.5-lnb-f0.50-b20: 20
  reference: box-r1.5-lnb-f0.50-b20
  t_max: 500
results: results/box_study  # its own folder: its dem_noise.csv and report are not the validation's
dem_archive: results/validation/dem
dem_archive_only: true
one_way: false
figure_times: 5
dem: {threads: 1, mpi: 1, mem_mb: 2000, runtime_min: 120}
