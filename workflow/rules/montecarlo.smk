# Stage: Monte Carlo campaigns beyond the book (docs/montecarlo.md): a case of the workflow on
# dispersed plants and instruments, the samples in chunks (one job each, scattered), gathered
# into samples.csv, summary.csv and correlations.csv, with a CDF and a rank-correlation figure.
# config checks: check_montecarlo (flexsc.stages.montecarlo) at parse time in common.smk
import math

from flexsc.control.montecarlo import chunk_names as _mc_chunk_names   # a numerics module: no stage at parse time

MONTECARLO = config["montecarlo"]
MC_CAMPAIGNS = MONTECARLO["campaigns"]
# per campaign: the artefact its runs start from (the coupling plant for the twin and the 6.4 slews,
# the bare hub-plate for 6.2 / 6.3.2.1, the spacecraft system for 6.3.2.2 and chapter 5), the design
# it runs (the H-infinity controller if its law is one, the shaped torque of a chapter-5 design),
# the nominal run's metrics, and the config its runs read (of the twin and 6.4 only the named case
# among the cases, of an attitude subsystem only the named run's subsection, of chapter 5 the slew,
# the design intervals and the solver)
_MC_PLANTS = {("attitude_smc", "spacecraft"): SC_SYSTEM, ("attitude_smc", "hub_plate"): results("system/hub_plate.h5"),
              ("attitude_hinf", "hub_plate"): results("system/hub_plate.h5")}
_MC_NOMINAL = {"testbed": "testbed/metrics/{case}.csv", "coupling": "coupling/metrics/{case}.csv",
               "attitude_smc": "attitude/metrics/smc_{case}.csv", "attitude_hinf": "attitude/metrics/hinf_{case}.csv",
               "shaping": "shaping/metrics/{case}.csv"}
_MC_RUN_SECTIONS = ("hub_plate", "spacecraft", "spacecraft_tv", "metrics_cases")
# CPU seconds allowed per sample, about 4x the measured cost (tests/benchmarks/bench_testbed.py,
# bench_hub_plate_loop.py; the chunk logs print it): the compiled twin ~25 ms, the compiled
# hub-plate loops of 6.2-6.4 40-65 ms, the compiled spacecraft SMC loop ~0.15 s, the chapter-5
# slew ~0.13 s
_MC_SAMPLE_S = {"testbed": 0.1, "coupling": 0.25, "attitude_hinf": 0.25, "attitude_smc": 0.25, "shaping": 0.5}
MC_SAMPLE_S = {name: 0.6 if (c["subsystem"], c["case"]) == ("attitude_smc", "spacecraft") else _MC_SAMPLE_S[c["subsystem"]]
               for name, c in MC_CAMPAIGNS.items()}


_MC_DESIGNS = {"attitude_hinf": lambda case: [results("control/hinf_hub_plate.h5")],
               "coupling": lambda case: COUPLING_CONTROLLER[case],
               "shaping": lambda case: [results(f"shaping/{case}.h5")]}


# the config a campaign's runs read: a twin case what its run reads (TESTBED_CASE_CFG), not the
# twin's studies; a 6.4 slew the coupling config with its case alone; chapter 5 the slew, the design
# intervals and the solver; an attitude subsystem its config without the other runs' sections
_MC_RUN_CFG = {"testbed": lambda case: TESTBED_CASE_CFG[case],
               "coupling": lambda case: {**config["coupling"], "cases": {case: config["coupling"]["cases"][case]}},
               "shaping": lambda case: {k: config["shaping"][k] for k in ("maneuver", "design", "solver")}}
_MC_ATTITUDE_CFG = lambda sub, case: {k: v for k, v in config[sub].items() if k not in _MC_RUN_SECTIONS or k == case}


MC_INPUTS = {
    name: {"plant": SC_SYSTEM if c["subsystem"] == "shaping" else _MC_PLANTS.get((c["subsystem"], c["case"]), COUPLING_PLANT),
           "design": _MC_DESIGNS.get(c["subsystem"], lambda case: [])(c["case"]),
           "nominal": results(_MC_NOMINAL[c["subsystem"]].format(case=c["case"])),
           # in key order: an overlay moves the keys it touches first in the merged config
           "cfg": dict(sorted((_MC_RUN_CFG[c["subsystem"]](c["case"]) if c["subsystem"] in _MC_RUN_CFG else
                               _MC_ATTITUDE_CFG(c["subsystem"], c["case"])).items()))}
    for name, c in MC_CAMPAIGNS.items()
}


rule montecarlo_chunk:
    input:
        plant=lambda w: MC_INPUTS[w.campaign]["plant"],
        design=lambda w: MC_INPUTS[w.campaign]["design"],
    output:
        results("montecarlo/{campaign}/chunks/{chunk}.csv"),
    wildcard_constraints:
        campaign="|".join(MC_CAMPAIGNS) or "no-campaign",
        chunk=r"\d{7}-\d{7}",
    params:
        cfg=lambda w: MC_INPUTS[w.campaign]["cfg"],
        campaign=lambda w: MC_CAMPAIGNS[w.campaign],
    log:
        logs("montecarlo/{campaign}/chunk_{chunk}.log"),
    benchmark:
        benchmarks("montecarlo/{campaign}/chunk_{chunk}.tsv")
    resources:
        mem_mb=500,
        # minutes: 2 + the chunk at the allowance per sample of its run (MC_SAMPLE_S)
        runtime=lambda w: 2 + math.ceil(int(MC_CAMPAIGNS[w.campaign]["chunk"]) * MC_SAMPLE_S[w.campaign] / 60),
    threads: 1
    conda:
        ENV
    script:
        "../scripts/montecarlo_chunk.py"


rule montecarlo_gather:
    input:
        chunks=lambda w: [results(f"montecarlo/{w.campaign}/chunks/{c}.csv")
                          for c in _mc_chunk_names(int(MC_CAMPAIGNS[w.campaign]["samples"]), int(MC_CAMPAIGNS[w.campaign]["chunk"]))],
        nominal=lambda w: MC_INPUTS[w.campaign]["nominal"],
    output:
        samples=report_file(results("montecarlo/{campaign}/samples.csv")),
        summary=report_file(results("montecarlo/{campaign}/summary.csv")),
        correlations=report_file(results("montecarlo/{campaign}/correlations.csv")),
    wildcard_constraints:
        campaign="|".join(MC_CAMPAIGNS) or "no-campaign",
    params:
        caption=lambda w: report_caption([results(f"montecarlo/{w.campaign}/{f}")
                                          for f in ("samples.csv", "summary.csv", "correlations.csv")]),
        campaign=lambda w: MC_CAMPAIGNS[w.campaign],
        confidence=MONTECARLO["confidence"],
        interval=MONTECARLO["interval"],
    log:
        logs("montecarlo/{campaign}/gather.log"),
    benchmark:
        benchmarks("montecarlo/{campaign}/gather.tsv")
    resources:
        mem_mb=500,
        runtime=2,
    threads: 1
    conda:
        ENV
    script:
        "../scripts/montecarlo_gather.py"


rule montecarlo_figures:
    input:
        samples=results("montecarlo/{campaign}/samples.csv"),
        summary=results("montecarlo/{campaign}/summary.csv"),
        correlations=results("montecarlo/{campaign}/correlations.csv"),
    output:
        cdf=report_file(results("montecarlo/{campaign}/cdf.png")),
        correlations=report_file(results("montecarlo/{campaign}/correlations.png")),
    wildcard_constraints:
        campaign="|".join(MC_CAMPAIGNS) or "no-campaign",
    params:
        caption=lambda w: report_caption([results(f"montecarlo/{w.campaign}/cdf.png"),
                                          results(f"montecarlo/{w.campaign}/correlations.png")]),
        campaign=lambda w: MC_CAMPAIGNS[w.campaign],
    log:
        logs("montecarlo/{campaign}/figures.log"),
    benchmark:
        benchmarks("montecarlo/{campaign}/figures.tsv")
    resources:
        mem_mb=500,
        runtime=2,
    threads: 1
    conda:
        ENV
    script:
        "../scripts/montecarlo_figures.py"


TARGETS["montecarlo"] = [results(f"montecarlo/{c}/{f}") for c in MC_CAMPAIGNS
                         for f in ("summary.csv", "cdf.png", "correlations.png")]
