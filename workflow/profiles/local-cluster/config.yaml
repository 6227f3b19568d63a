# A cluster in a box: the cluster-generic executor submits every job as its own detached process
# from its jobscript, exactly as a batch scheduler would (the submit command below is a local
# stand-in for sbatch/qsub: it starts the jobscript detached and prints its process id as the
# external job id; the jobscript writes Snakemake's jobfinished/jobfailed markers, which the
# executor polls). It shows that jobs share no hidden state; used by tests/test_cluster.py.
#   pip install -e ".[slurm]"; snakemake --profile workflow/profiles/local-cluster
executor: cluster-generic
cluster-generic-submit-cmd: "bash -c 'nohup setsid bash \"$0\" > \"$0.out\" 2>&1 < /dev/null & echo $!'"
jobs: 2
latency-wait: 5
rerun-incomplete: true
