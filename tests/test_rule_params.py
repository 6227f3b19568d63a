"""Each rule's params hold the values it reads (chapters 6-7): a config change reruns the jobs
that use it and those downstream of them, nothing else.  Checked on the DAG that Snakemake
builds (dry run, no job runs), by the non-derived params of every job with and without an
overlay; the ``code`` param (the script's code hash) is left out."""
import json
import os
from pathlib import Path

import pytest
import yaml

TARGETS = ["results/tables/attitude_metrics.csv", "results/figures/fig_6_2.png", "results/tables/coupling_metrics.csv",
           "results/tables/testbed_metrics.csv", "results/tables/testbed_7_3_sensitivity.csv",
           "results/tables/ppf_impulse.csv", "results/figures/fig_4_7.png", "results/tables/table_3_4.csv",
           "results/tables/table_3_5.csv", "results/montecarlo/coupling_slew_10deg/summary.csv",
           "results/montecarlo/coupling_slew_10deg_hinf/summary.csv", "results/montecarlo/hinf_hub_plate/summary.csv"]


def _jobs(root, workdir, configfile=None) -> dict:
    """{rule[wildcards]: (params as JSON, upstream job keys)} of the DAG of TARGETS."""
    from snakemake.api import SnakemakeApi
    from snakemake.settings.enums import Quietness
    from snakemake.settings.types import ConfigSettings, DAGSettings, OutputSettings, ResourceSettings

    def key(j):
        return f"{j.rule.name}[{','.join(f'{k}={v}' for k, v in j.wildcards.items())}]"

    cwd = os.getcwd()
    try:
        with SnakemakeApi(OutputSettings(quiet={Quietness.ALL}, dryrun=True)) as api:
            wf = api.workflow(resource_settings=ResourceSettings(cores=1),
                              config_settings=ConfigSettings(configfiles=[configfile] if configfile else []),
                              snakefile=root / "Snakefile", workdir=workdir)._workflow
            wf.dag_settings = DAGSettings(targets=set(TARGETS))
            wf._prepare_dag(forceall=True, ignore_incomplete=True, lock_warn_only=True, nolock=True)
            wf._build_dag()
            return {key(j): (json.dumps({k: v for k, v in j.params.items() if k != "code"}, default=str),
                             [key(d) for d in wf.dag.dependencies[j]]) for j in wf.dag.jobs}
    finally:
        os.chdir(cwd)


def _rerun(base: dict, new: dict) -> set:
    """Jobs whose params differ, and every job downstream of one."""
    out = {k for k in new if new[k][0] != base.get(k, (None,))[0]}
    grown = True
    while grown:
        grown = False
        for k, (_, deps) in new.items():
            if k not in out and any(d in out for d in deps):
                out.add(k)
                grown = True
    return out


@pytest.fixture(scope="module")
def dags(root, tmp_path_factory):
    work = tmp_path_factory.mktemp("params")
    overlays = {"wing_rate": {"attitude_hinf": {"spacecraft": {"wing_rate_dps": 3.0}}},
                "plate_damping": {"hub_plate": {"damping_ratio": 0.02}},
                "twin_damping": {"testbed": {"zeta": 0.005}},
                "ppf_speed": {"smart_beam": {"ppf": {"Omega_book": 3.0}}},
                "host_beam": {"beams": {"example_3": {"I_s": 7.0e-5}}},
                "other_beam": {"beams": {"example_1": {"I_s": 1.5}}},
                "new_case": {"coupling": {"cases": {"my_hinf_60": {
                    "theta0_deg": 60.0, "law": "hinf", "torque_limit": 0.1, "ppf": True, "t_end": 80.0,
                    "during": [0.0, 60.0], "after": [61.0, 80.0]}}}},
                "hinf_weights": {"attitude_hinf": {"hub_plate": {"weights": {"theta": 3.0}}}}}
    out = {"base": _jobs(root, work)}
    for name, ov in overlays.items():
        f = work / f"{name}.yaml"
        f.write_text(yaml.safe_dump(ov))
        out[name] = _jobs(root, work, Path(f))
    return out


def test_wing_rate_reruns_only_the_turning_wing_simulation(dags):
    """The H-infinity designs (and the wings-held run) do not read the wing rate of 6.3.2.2."""
    assert _rerun(dags["base"], dags["wing_rate"]) == {"hinf_sim_spacecraft_tv[]", "hinf_figures[]",
                                                        "attitude_metrics[]"}


def test_plate_damping_reruns_every_plate_simulation_and_no_spacecraft_job(dags):
    """hub_plate.damping_ratio is the plate's one key: the hub-plate model and everything that
    simulates the plate rerun (through results/system/hub_plate.h5), the mesh and the spacecraft
    cases do not."""
    r = _rerun(dags["base"], dags["plate_damping"])
    assert {"modal_hub_plate[]", "smc_hub_plate[]", "hinf_design_hub_plate[]", "hinf_sim_hub_plate[]",
            "coupling_plant[]", "testbed_sim[testbed_case=smc_ppf]"} <= r
    assert not {k for k in r if k.startswith(("mesh_hub_plate", "hinf_design_spacecraft", "hinf_sim_spacecraft",
                                              "smc_spacecraft", "spacecraft_"))}


def test_twin_damping_reruns_only_the_twin(dags):
    r = _rerun(dags["base"], dags["twin_damping"])
    assert r and all(k.startswith("testbed_") for k in r), sorted(r)
    assert "testbed_sim[testbed_case=bang_bang]" in r


def test_ppf_design_speed_reruns_the_fixed_speed_ppf_and_not_the_spin_ramp(dags):
    """The 4.3.2.3 schedule and ramp design on their own speed grid: the 4.3.2.1 design speed
    (smart_beam.ppf.Omega_book) reruns the fixed-speed PPF cases only."""
    r = _rerun(dags["base"], dags["ppf_speed"])
    assert {"control_ppf[]", "simulate_ppf[]", "ppf_report[]"} <= r
    assert not {k for k in r if k.startswith(("control_ppf_schedule", "simulate_spin_ramp", "smart_beam_model"))}


def test_host_beam_has_one_home(dags):
    """beams.example_3 is the smart beam's host (smart_beam.beam) and the Example III beam of the
    spinning-beam tables: changing it reruns both chains; another beam reruns neither."""
    r = _rerun(dags["base"], dags["host_beam"])
    assert {"smart_beam_model[]", "control_ppf_schedule[]", "simulate_spin_ramp[]"} <= r
    assert any("example_3" in k for k in r)
    other = _rerun(dags["base"], dags["other_beam"])
    assert other and not {k for k in other if "smart_beam" in k or "ppf" in k or "spin_ramp" in k}


def test_a_new_coupling_case_reruns_no_campaign(dags):
    """A campaign's jobs read only their own case: a user's new 6.4 case adds its simulation and
    the table, and no Monte Carlo chunk reruns (the merged config puts the touched case first)."""
    r = _rerun(dags["base"], dags["new_case"])
    assert "coupling_sim[coupling_case=my_hinf_60]" in r
    assert not {k for k in r if k.startswith("montecarlo_") or k.startswith("coupling_plant")}, sorted(r)


def test_hinf_design_reruns_its_users(dags):
    """The hub-plate H-infinity weights rerun the design, its 6.2 run, the law: hinf coupling
    cases and their campaigns, not the SMC coupling cases or their campaign."""
    r = _rerun(dags["base"], dags["hinf_weights"])
    assert {"hinf_design_hub_plate[]", "hinf_sim_hub_plate[]", "coupling_sim[coupling_case=slew_10deg_hinf]"} <= r
    for campaign in ("coupling_slew_10deg_hinf", "hinf_hub_plate"):
        assert any(k.startswith(f"montecarlo_chunk[campaign={campaign},chunk=") for k in r), (campaign, sorted(r))
    assert not {k for k in r if "coupling_case=slew_10deg]" in k or "campaign=coupling_slew_10deg," in k}, sorted(r)
