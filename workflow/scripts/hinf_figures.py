"""Rule hinf_figures: Figs 6.2-6.7 (the H-infinity simulations; the book's are lost, the
content and captions are this project's, catalogued in workflow/rules/attitude_hinf.smk)."""
import _checkout  # noqa: F401  (the checkout's flexsc first)

from flexsc.io.artefacts import load
from flexsc.io.rule_io import rule_log
from flexsc.reports import attitude_hinf as rep


def main(snakemake):
    with rule_log(snakemake) as log:
        cap = snakemake.params.captions
        out = dict(zip(rep.FIGURES, snakemake.output))
        hub = load(snakemake.input.hub)
        sc_c = load(snakemake.input.sc)
        sc_tv = load(snakemake.input.sc_tv)
        design_tv = load(snakemake.input.design_tv)
        prov = {"config": {"captions": dict(cap)}, "inputs": list(snakemake.input)}
        rep.fig_hub_slew(hub, cap["fig_6_2"], out["fig_6_2"], prov)
        rep.fig_hub_vibration(hub, cap["fig_6_3"], out["fig_6_3"], prov)
        rep.fig_hub_disturbance(hub, cap["fig_6_4"], out["fig_6_4"], prov)
        rep.fig_sc_attitude(sc_c, sc_tv, cap["fig_6_5"], out["fig_6_5"], prov)
        rep.fig_sc_torque_tip(sc_tv, cap["fig_6_6"], out["fig_6_6"], prov)
        rep.fig_frozen(design_tv, cap["fig_6_7"], out["fig_6_7"], prov)
        log.info("wrote %s", list(out.values()))


if __name__ == "__main__":
    from flexsc.io.debug import run_rule_script

    run_rule_script(main, globals(), __file__)   # under Snakemake or from the command line (--target, --help)
