# SLURM through the Snakemake executor plugin (pip install snakemake-executor-plugin-slurm==2.8.0):
#   snakemake --profile profiles/slurm --configfile workflow/config/paper_full.yaml
# Rules declare threads, mem_mb, runtime (minutes) and, for DEM, tasks (MPI ranks) and
# cpus_per_task; set the account and partition for your site below, nothing in the rules.
executor: slurm
jobs: 50
latency-wait: 60
printshellcmds: true
rerun-incomplete: true
retries: 1
default-resources:
  slurm_account: "YOUR_ACCOUNT"
  slurm_partition: "YOUR_PARTITION"
  mem_mb: 1000
  runtime: 30
