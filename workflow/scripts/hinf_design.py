"""Rules hinf_design_hub_plate, hinf_design_spacecraft, hinf_design_spacecraft_tv: the
H-infinity designs of book 6.2 -> results/control/hinf_<case>.h5.

hub_plate / spacecraft: constant parameters, DGKF on the epsilon-regularised plant (own Riccati
construction), checked against SLICOT SB10FD at the same level and hinfsyn's optimal level, plus
the state-feedback Riccati design.  spacecraft_tv: the robust small-gain design for the turning
wings and the frozen-gamma check (stability, closed-loop norm) of it and of the constant design."""
import _checkout  # noqa: F401  (the checkout's flexsc first)
import numpy as np

from flexsc.control import hinf as H
from flexsc.io.artefacts import Q, load, write_h5
from flexsc.io.rule_io import rule_log
from flexsc.stages import attitude_hinf as stage
from flexsc.stages.spacecraft import model_from_artefact
from flexsc.structures.hub_plate import hub_plate_from_artefact


def _controller(art, grp="controller"):
    return H.Controller(*(np.asarray(art[f"{grp}/{k}"], float) for k in "ABCD"))


def main(snakemake):
    with rule_log(snakemake) as log:
        p = snakemake.params
        cfg = dict(p.cfg)
        kind = p.kind
        if kind == "hub_plate":
            c = cfg["hub_plate"]
            # the plate's modal damping is the artefact's (hub_plate.damping_ratio)
            hp = hub_plate_from_artefact(load(snakemake.input.system)).truncated(int(c["n_modes"]))
            P0 = stage._plant(hp.J_total, hp.D, hp.omega, hp.zeta, c["weights"], tip=hp.tip[None])
        else:
            c = cfg["spacecraft"]
            model = model_from_artefact(load(snakemake.input.system))
            model.zeta = np.full(model.N, float(c["damping_ratio"]))   # the H-infinity cases' damping
            co = model.coefficients(np.radians(float(c["gamma_nominal_deg"])), False)
            P0 = stage._plant(co["J"], co["D"], model.omega, float(c["damping_ratio"]), c["weights"])
        if kind in ("hub_plate", "spacecraft"):
            d = stage.design_constant(P0, cfg, c["hinfsyn_initial_level"])
            r = d["dgkf"]
            log.info("DGKF: optimal level %.6g (SLICOT %.6g), design level %.6g; rho(XY) %.4g < %.4g; "
                     "Riccati residuals X %.2e, Y %.2e", d["gamma_opt"], d["gamma_hinfsyn"], d["gamma"], r.rho,
                     d["gamma"] ** 2, r.residual_X, r.residual_Y)
            log.info("closed-loop norm: own iteration %.8g, SLICOT AB13DD %.8g, with SB10FD's controller %.8g",
                     d["norm_own"], d["norm_slicot"], d["norm_sb10fd"])
            agree = abs(d["norm_own"] - d["norm_sb10fd"]) / d["norm_own"]
            if agree > float(cfg["agreement_rtol"]) or not d["norm_own"] < d["gamma"]:
                raise RuntimeError(f"own DGKF and SB10FD disagree ({agree:.2e}) or the norm {d['norm_own']:.6g} "
                                   f"is not below the level {d['gamma']:.6g}")
            log.info("state feedback: optimal level %.6g, design %.6g, closed-loop norm %.6g, residual %.2e",
                     d["sf_gamma_opt"], d["sf_gamma"], d["sf_norm"], d["sf_residual"])
            data = stage.design_h5(d, "dgkf")
            data["agreement_rel"] = Q(agree, "1", "|norm(own) - norm(SB10FD)| / norm(own)")
            log.info("bisection + DGKF design time %.2f s", d["time_dgkf_s"])   # logged, not stored
        else:
            d = stage.design_robust(model, cfg, c)
            log.info("robust: level %.6g, ||T_DeltaDelta|| %.6g, certified |delta| <= %.3g (radius %.3g); "
                     "rho(M_nom^-1 E_i) = %s (box beyond 1/max contains singular mass matrices)", d["gamma"],
                     d["T_delta_norm"], d["certified_radius"], d["radius"], np.round(d["rho_MinvE"], 4).tolist())
            data = stage.design_h5(d, "robust")
            log.info("design time %.2f s", d["time_design_s"])                  # logged, not stored
            nominal = _controller(load(snakemake.input.nominal))
            w = c["weights"]

            def P_of(g):
                cc = model.coefficients(g, False)
                return H.regularise(stage._plant(cc["J"], cc["D"], model.omega, float(c["damping_ratio"]), w),
                                    float(cfg["epsilon"]))

            data["frozen"] = {}
            for name, K in (("robust", d["K"]), ("nominal", nominal)):
                gr = stage.frozen_grid(model, K, c, P_of)
                log.info("frozen grid (%s): max Re(pole) %.4g 1/s, worst norm %.6g at %g deg", name,
                         gr["abscissa"].max(), gr["norm"].max(), gr["gamma_deg"][np.argmax(gr["norm"])])
                data["frozen"][name] = {"gamma_deg": Q(gr["gamma_deg"], "deg", "frozen wing angle"),
                                        "abscissa": Q(gr["abscissa"], "1/s", "closed-loop spectral abscissa"),
                                        "norm": Q(gr["norm"], "1", "closed-loop H-infinity norm (performance channel)")}
        write_h5(snakemake.output[0], data, config=cfg, attrs={"case": f"hinf_{kind}"},
                 inputs=list(snakemake.input))


if __name__ == "__main__":
    from flexsc.io.debug import run_rule_script

    run_rule_script(main, globals(), __file__)   # under Snakemake or from the command line (--target, --help)
