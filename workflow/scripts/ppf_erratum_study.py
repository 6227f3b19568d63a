"""Rule ppf_erratum_study: the evidence of the 4.3.2 PPF parameters -> results/tables/
sec_4_3_2_readings.csv (readings of the beam: critical speed, frequencies at 1.2 pi rad/s and at the
speed of the book's first filter), sec_4_3_2_book_rule.csv (the book's K_c, C_c rule on its printed
frequencies), sec_4_3_2_speed_cases.csv (the PPF case at the run speed and at the f1 speed),
sec_4_3_2_book_gains.csv (the book's printed compensator run on this model)."""
import _checkout  # noqa: F401  (the checkout's flexsc first)
import numpy as np
import yaml

from flexsc.io.artefacts import write_table
from flexsc.io.rule_io import rule_log
from flexsc.reports.smart_beam import ppf_erratum_tables
from flexsc.stages import smart_beam_errata as E
from flexsc.stages.smart_beam import _ppf_setup


def main(snakemake):
    with rule_log(snakemake) as log:
        p = snakemake.params
        cfg = {**p.model, "ppf": p.ppf, "sim": p.sim}
        book = yaml.safe_load(open(snakemake.input.book))
        bp = book["ppf"]
        f1 = float(np.sqrt(bp["design"]["Kc"][0]) / (2 * np.pi))     # the book's first filter frequency
        fvec = [f1] + list(bp["frequencies_hz_at_1_2pi"][1:])
        readings = E.design_speed_readings(cfg, p.study["readings"], fvec)
        rule = E.book_rule(bp["frequencies_hz_at_1_2pi"], p.ppf["zeta_c"])
        Om1 = next(r["Omega_f1"] for r in readings if r["reading"] == p.ppf.get("tune_to", "patched"))
        cases = {"run_speed": E.ppf_case_at(cfg, _ppf_setup(cfg)[2]), "f1_speed": E.ppf_case_at(cfg, Om1),
                 "rest": E.ppf_case_at(cfg, 0.0)}
        gains = E.book_gains_case(cfg, bp["design"]["Kc"], bp["design"]["Cc"], bp["design"]["G"], p.study["gain_scales"])
        ratios = {"design": np.asarray(bp["design"]["G"]) / cases["run_speed"]["G"],
                  "rest": np.asarray(bp["rest"]["G"]) / cases["rest"]["G"]}
        t = ppf_erratum_tables(readings, rule, cases, gains, ratios, book)
        for k in ("readings", "rule", "cases", "book_gains"):
            write_table(getattr(snakemake.output, k), t[k])
            log.info("%s\n%s", k, t[k].to_string())


if __name__ == "__main__":
    from flexsc.io.debug import run_rule_script

    run_rule_script(main, globals(), __file__)   # under Snakemake or from the command line (--target, --help)
