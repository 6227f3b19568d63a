# Local default profile: Snakemake (>= 8) reads workflow/profiles/default automatically.
# Command-line flags override it (e.g. `snakemake --cores 1`).
cores: all
# resume after an interruption: jobs whose outputs were left incomplete are rerun
rerun-incomplete: true
show-failed-logs: true
