# The one-node test cluster of scripts/slurm/install_and_start.sh (tests/cluster): the site
# profile (profiles/slurm) but for what that cluster lacks. It has no accounting database, so
# no account (slurm-no-account, no slurm_account) and job states from squeue (its MinJobAge
# keeps finished jobs listed); status checks start after 5 s instead of 40 s, as its jobs are
# short. Also scaled to one small node: partition "debug", 4 jobs at a time (not 50), a
# latency-wait of 10 s (not 60) and no retries (not 1). tests/pipeline/test_profiles.py fails
# when the two profiles differ in any other key.
executor: slurm
jobs: 4
latency-wait: 10
printshellcmds: true
rerun-incomplete: true
retries: 0
slurm-no-account: true
slurm-status-command: squeue
slurm-init-seconds-before-status-checks: 5
default-resources:
  slurm_partition: "debug"
  mem_mb: 1000
  runtime: 30
