"""Cluster execution (README, "On a cluster"): a slice of the reduced workflow (the spinning-beam tables 3.2
and 3.4, the hub-plate chain up to its SMC simulation and a Monte Carlo campaign of the twin, its two
chunks each a job, 15 jobs) run through the real
cluster-generic executor plugin with ``--profile workflow/profiles/local-cluster`` (every job its own
detached process started from its jobscript) gives the same HDF5 datasets and CSV tables as the local
reduced build: the jobs share no hidden state.  And ``snakemake -n --profile workflow/profiles/slurm`` parses
and plans the whole reduced workflow (the SLURM plugin is in the test extras)."""
import re

import h5py
import numpy as np
import pandas as pd
import pytest
from conftest import planned_jobs, snakemake_output

SLICE = ["results/tables/table_3_2.csv", "results/tables/table_3_4.csv", "results/tables/hub_plate_parameters.csv",
         "results/sim/smc_hub_plate.h5", "results/montecarlo/twin_smc/summary.csv"]
SLICE_JOBS = {"mesh_beam": 2, "modal_sweep": 2, "table_3_2": 1, "table_3_4": 1, "mesh_hub_plate": 1,
              "modal_hub_plate": 1, "hub_plate_parameters": 1, "smc_hub_plate": 1, "coupling_plant": 1,
              "testbed_sim": 1, "montecarlo_chunk": 2, "montecarlo_gather": 1}


def _datasets(path):
    out = {}
    with h5py.File(path, "r") as f:
        f.visititems(lambda name, obj: out.__setitem__(name, obj[()]) if isinstance(obj, h5py.Dataset) else None)
        attrs = {k: f.attrs[k] for k in ("config_sha256", "content_sha256", "code_sha256") if k in f.attrs}
    return out, attrs


@pytest.mark.integration
def test_cluster_executor_matches_local_run(root, reduced_build, tmp_path):
    """The local run is the reduced build of the session (the same config, --cores 2); the slice is
    built again, from nothing, through the executor."""
    local, cluster = reduced_build, tmp_path / "cluster"
    cluster.mkdir()
    assert planned_jobs(snakemake_output(root, cluster, *SLICE, "-n", "--quiet", "rules")) == SLICE_JOBS
    out = snakemake_output(root, cluster, *SLICE, "--profile", str(root / "workflow" / "profiles" / "local-cluster"),
                           "--seconds-between-status-checks", "1")
    # every job was submitted through the executor as its own process (external job id = its pid)
    assert "Provided remote nodes" in out, out[-2000:]
    pids = re.findall(r"Submitted job \d+ with external jobid '(\d+)'", out)
    assert len(pids) == len(set(pids)) == sum(SLICE_JOBS.values()), out[-2000:]
    assert f"{sum(SLICE_JOBS.values())} of {sum(SLICE_JOBS.values())} steps (100%) done" in out, out[-2000:]
    h5 = sorted(p.relative_to(cluster) for p in (cluster / "results").rglob("*.h5"))
    assert len(h5) >= 7 and all((local / rel).is_file() for rel in h5), h5
    for rel in h5:
        (a, ra), (b, rb) = _datasets(local / rel), _datasets(cluster / rel)
        assert a.keys() == b.keys(), rel
        for name in a:
            np.testing.assert_array_equal(a[name], b[name], err_msg=f"{rel}:{name}")
        assert ra == rb, rel
    csv = sorted(p.relative_to(cluster) for p in (cluster / "results").rglob("*.csv"))
    assert len(csv) >= 5 and all((local / rel).is_file() for rel in csv), csv
    for rel in csv:
        pd.testing.assert_frame_equal(pd.read_csv(local / rel), pd.read_csv(cluster / rel), check_exact=True)


def test_slurm_profile_dry_run(root, tmp_path):
    pytest.importorskip("snakemake_executor_plugin_slurm",
                        reason="the optional SLURM executor plugin (pip install -e '.[slurm]')")
    out = snakemake_output(root, tmp_path, "-n", "--quiet", "rules", "--profile",
                           str(root / "workflow" / "profiles" / "slurm"), timeout=120)
    jobs = planned_jobs(out)
    assert jobs["all"] == 1 and sum(jobs.values()) > 100
    assert not any((tmp_path / d).exists() for d in ("results", "logs"))     # planned, nothing run
