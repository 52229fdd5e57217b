# Picked up by `snakemake` in this folder without --profile (workflow-specific default profile).
printshellcmds: true
# A killed DEM job leaves its restart files; rerunning the job resumes from them.
rerun-incomplete: true
keep-going: false
