# Stage: Monte Carlo campaigns beyond the book (docs/montecarlo.md): a case of the workflow on
# dispersed plants and instruments, the samples in chunks (one job each, scattered), gathered
# into samples.csv, summary.csv and correlations.csv, with a CDF and a rank-correlation figure.
# config checks: check_montecarlo (flexsc.stages.montecarlo) at parse time in common.smk
from flexsc.control.montecarlo import chunk_names as _mc_chunk_names   # a numerics module: no stage at parse time

MONTECARLO = config["montecarlo"]
MC_CAMPAIGNS = MONTECARLO["campaigns"]


rule montecarlo_chunk:
    input:
        plant=results("coupling/plant.h5"),
    output:
        results("montecarlo/{campaign}/chunks/{chunk}.csv"),
    wildcard_constraints:
        campaign="|".join(MC_CAMPAIGNS) or "no-campaign",
        chunk=r"\d{7}-\d{7}",
    params:
        cfg=lambda w: config[MC_CAMPAIGNS[w.campaign]["subsystem"]],
        campaign=lambda w: MC_CAMPAIGNS[w.campaign],
    log:
        logs("montecarlo/{campaign}/chunk_{chunk}.log"),
    benchmark:
        benchmarks("montecarlo/{campaign}/chunk_{chunk}.tsv")
    resources:
        mem_mb=500,
        # measured: ~25 ms of CPU per 60 s twin sample with the compiled loop (tests/benchmarks/bench_testbed.py);
        # 0.1 s allowed per sample
        runtime=lambda w: 2 + int(MC_CAMPAIGNS[w.campaign]["chunk"]) // 600,
    threads: 1
    conda:
        ENV
    script:
        "../scripts/montecarlo_chunk.py"


rule montecarlo_gather:
    input:
        chunks=lambda w: [results(f"montecarlo/{w.campaign}/chunks/{c}.csv")
                          for c in _mc_chunk_names(int(MC_CAMPAIGNS[w.campaign]["samples"]), int(MC_CAMPAIGNS[w.campaign]["chunk"]))],
        nominal=lambda w: results(f"{MC_CAMPAIGNS[w.campaign]['subsystem']}/metrics/{MC_CAMPAIGNS[w.campaign]['case']}.csv"),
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
