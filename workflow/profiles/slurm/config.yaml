# SLURM profile: `pip install -e ".[slurm]"`, then
#   snakemake --profile workflow/profiles/slurm
# Every job is submitted with sbatch using the rule's threads and resources (mem_mb, runtime in
# minutes), declared on every rule. Set your account/partition below or on the command line
# (`--default-resources slurm_account=ABC slurm_partition=short`).
executor: slurm
jobs: 50
latency-wait: 60
rerun-incomplete: true
show-failed-logs: true
default-resources:
  mem_mb: 2000
  runtime: 30
