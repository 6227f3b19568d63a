"""Tables and figures of the smart beam (book 4.2-4.4): PPF gains and responses (Figs 4.5-4.6), the
saturated cases (Figs 4.2-4.4), the spin ramp (Fig 4.7), SMC against LQR, and the studies of the
PPF cases (damping models, random-load readings, spin ramps: 4.3.2.1-4.3.2.3)."""
from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from ..control.lti_sim import envelope_reduction
from ..io.figures import plt, save_figure
from ..stages.smart_beam import SAT_CASES, TIP

if TYPE_CHECKING:  # imported where used: a rule job imports only what it runs
    import pandas as pd

__all__ = ["ppf_tables", "ppf_gains_table", "fig_ppf_response", "saturated_table", "fig_saturated",
           "spin_ramp_table", "fig_spin_ramp", "smc_table", "fig_smc_vs_lqr", "ppf_gap_tables", "ramp_gap_table",
           "ppf_erratum_tables"]

_TIP = (("y deflection (mm)", 1e3), ("z deflection (mm)", 1e3), ("torsion (deg)", 180 / np.pi))
#: the tip outputs (stages.smart_beam.TIP) in the study tables: scale from SI and units
_TIP_UNITS = {"y": (1e3, "mm"), "z": (1e3, "mm"), "torsion": (180 / np.pi, "deg")}


def ppf_tables(sims: dict, window: float, book: dict) -> tuple[pd.DataFrame, pd.DataFrame]:
    """(ppf_impulse table, ppf_random table) of 4.3.2 (Figs 4.5-4.6) from the simulation artefacts
    (stages.smart_beam.ppf_simulations): peak tip deflections, the envelope reduction over the last
    ``window`` s and the random-load peak reductions, against the book."""
    import pandas as pd

    imp = sims["impulse"]
    t = np.asarray(imp["t"])
    rows = []
    for loop in ("open", "closed"):
        y = np.asarray(imp[loop])
        for k, d in enumerate(("y", "z")):
            for qty, val in (("max_deflection_mm", 1e3 * np.abs(y[:, k]).max()),
                             ("reduction_50s_pct", 100 * envelope_reduction(t, y[:, k], window))):
                b = book.get(loop, {}).get(d, {}).get(qty)
                rows.append({"loop": loop, "direction": d, "quantity": qty, "value": val,
                             "book": np.nan if b is None else b,
                             "rel_error": np.nan if b is None else (val - b) / b})
    imp_df = pd.DataFrame(rows)
    wide = imp_df.pivot_table(index=["loop", "direction"], columns="quantity", values="value").reset_index()
    bk = imp_df.pivot_table(index=["loop", "direction"], columns="quantity", values="book", dropna=False).reset_index()
    wide = wide.merge(bk, on=["loop", "direction"], suffixes=("", "_book"))
    wide = wide.rename(columns={"max_deflection_mm_book": "book_max_deflection_mm",
                                "reduction_50s_pct_book": "book_reduction_50s_pct"})
    wide["book"] = [f"{a:g} mm" if np.isfinite(a) else (f"{b:g} %" if np.isfinite(b) else "")
                    for a, b in zip(wide["book_max_deflection_mm"], wide["book_reduction_50s_pct"])]
    wide = wide.sort_values(["loop", "direction"], key=lambda s: s.map({"open": 0, "closed": 1, "y": 0, "z": 1}))
    ran = sims["random"]
    scale = (1e3, 1e3, 180 / np.pi)
    rows = []
    for k, qname in enumerate(("y", "z", "torsion")):
        mo = scale[k] * np.abs(np.asarray(ran["open"])[:, k]).max()
        mc = scale[k] * np.abs(np.asarray(ran["closed"])[:, k]).max()
        rows.append({"quantity": qname, "units": "mm" if k < 2 else "deg", "max_open": mo, "max_closed": mc,
                     "reduction_pct": 100 * (1 - mc / mo), "book_reduction_pct": book.get("random_reduction_pct")})
    return wide[["loop", "direction", "max_deflection_mm", "reduction_50s_pct", "book",
                 "book_max_deflection_mm", "book_reduction_50s_pct"]], pd.DataFrame(rows)



def ppf_gains_table(ppf, book: dict) -> pd.DataFrame:
    """PPF filter stiffness Kc, damping Cc and gain G at rest and at the design speed, against the book.

    ``tuned_to``: the modes the filters follow (ppf.h5 attribute ``tune_to``, config ``ppf.tune_to``);
    ``value_bare`` / ``value_patched`` (Kc, Cc rows): the same filter tuned to the bare host beam / to the
    beam with its patches (omega_i^2 and omega_i scaled from the tuned value), with their ``rel_error_*``
    against the book, so that the table shows what the patches do to the match."""
    import pandas as pd

    tuned = str(ppf.attrs.get("tune_to", "patched"))
    rows = []
    for label in ("rest", "design"):
        w = {k: np.asarray(ppf[f"{label}/frequency_{k}"]) for k in ("bare", "patched")}
        for q in ("Kc", "Cc", "G"):
            for i, v in enumerate(np.asarray(ppf[f"{label}/{q}"])):
                b = book["ppf"][label][q][i]
                row = {"speed": label, "Omega": float(np.asarray(ppf[f"{label}/Omega"])), "quantity": q,
                       "mode": i + 1, "value": v, "book": b, "rel_error": (v - b) / b, "tuned_to": tuned}
                for k in ("bare", "patched"):
                    other = v * (w[k][i] / w[tuned][i]) ** {"Kc": 2, "Cc": 1}[q] if q != "G" else np.nan
                    row[f"value_{k}"] = other
                    row[f"rel_error_{k}"] = (other - b) / b
                rows.append(row)
    return pd.DataFrame(rows)


def fig_ppf_response(sim: dict, case: str, Omega: float, path) -> None:
    """Figs 4.5/4.6: open- and closed-loop tip response to the impulse or random tip load."""
    fig, axes = plt.subplots(3, 1, figsize=(7, 8), sharex=True)
    for k, (lab, sc) in enumerate(_TIP):
        axes[k].plot(sim["t"], sc * sim["open"][:, k], lw=0.8, label="open loop")
        axes[k].plot(sim["t"], sc * sim["closed"][:, k], lw=0.8, label="closed loop (PPF)")
        axes[k].set_ylabel(lab)
    axes[0].legend()
    axes[-1].set_xlabel("time (s)")
    fig.suptitle(f"Tip response, {case} tip load in z, Omega = {Omega:.4g} rad/s")
    fig.tight_layout()
    save_figure(fig, path, dpi=110)


def saturated_table(sims: dict, names, limit: float) -> pd.DataFrame:
    """Settling time and voltages of the saturated Cases I-III."""
    import pandas as pd

    rows = []
    for c, (_, _, title) in SAT_CASES.items():
        s = sims[c]
        u = np.asarray(s["u"])
        rows.append({"case": c, "description": title, "settling_time_s": float(s["settling_time"]),
                     **{f"max_voltage_{n}_V": float(np.abs(u[:, j]).max()) for j, n in enumerate(names)},
                     "max_commanded_voltage_V": float(np.abs(np.asarray(s["u_unsat"])).max()),
                     "voltage_limit_V": limit, "alpha_max": float(np.asarray(s["alpha"]).max())})
    return pd.DataFrame(rows)


def fig_saturated(sims: dict, names, limit: float, paths: dict) -> None:
    """Fig 4.2 (alpha of Case III), Fig 4.3 (voltages), Fig 4.4 (tip deflections); ``paths`` by figure."""
    fig, ax = plt.subplots(figsize=(7, 3.5))
    s = sims["case_3"]
    ax.plot(s["t"], s["alpha"])
    ax.set_xlabel("time (s)")
    ax.set_ylabel("alpha")
    ax.set_title("Time-varying parameter alpha (Case III)")
    fig.tight_layout()
    save_figure(fig, paths["fig_4_2"], dpi=110)
    fig, axes = plt.subplots(len(names), 1, figsize=(7, 3 * len(names)), sharex=True)
    for j, n in enumerate(names):
        for c, (_, _, title) in SAT_CASES.items():
            axes[j].plot(sims[c]["t"], np.asarray(sims[c]["u"])[:, j], lw=0.8, label=title)
        axes[j].axhline(limit, color="k", ls=":", lw=0.6)
        axes[j].axhline(-limit, color="k", ls=":", lw=0.6)
        axes[j].set_ylabel(f"actuator #{j + 1} ({n}) (V)")
    axes[0].legend(fontsize=8)
    axes[-1].set_xlabel("time (s)")
    fig.tight_layout()
    save_figure(fig, paths["fig_4_3"], dpi=110)
    fig, axes = plt.subplots(2, 1, figsize=(7, 6), sharex=True)
    for k, lab in enumerate(("y", "z")):
        for c, (_, _, title) in SAT_CASES.items():
            axes[k].plot(sims[c]["t"], 1e3 * np.asarray(sims[c]["tip"])[:, k], lw=0.8, label=title)
        axes[k].set_ylabel(f"tip {lab} (mm)")
    axes[0].legend(fontsize=8)
    axes[-1].set_xlabel("time (s)")
    fig.tight_layout()
    save_figure(fig, paths["fig_4_4"], dpi=110)


def spin_ramp_table(s) -> pd.DataFrame:
    """Settling times and peaks of the open loop and the invariable/variable PPF on the spin ramp."""
    import pandas as pd

    rows = []
    for law in ("open", "invariable", "variable"):
        for k, q in enumerate(("y", "z", "torsion")):
            y = np.asarray(s[f"{law}/tip"])[:, k]
            rows.append({"controller": law, "quantity": q,
                         "settling_time_s": float(np.asarray(s[f"{law}/settling_time"])[k]),
                         "max_abs": float(np.abs(y).max() * (1e3 if k < 2 else 180 / np.pi)),
                         "units": "mm" if k < 2 else "deg"})
    return pd.DataFrame(rows)


def fig_spin_ramp(s, path) -> None:
    """Fig 4.7: tip response under the invariable and the variable (scheduled) PPF."""
    fig, axes = plt.subplots(3, 1, figsize=(7, 8), sharex=True)
    t = np.asarray(s["t"])
    for k, (lab, sc) in enumerate(_TIP):
        for law, name in (("invariable", "Invariable controller"), ("variable", "Variable controller")):
            axes[k].plot(t, sc * np.asarray(s[f"{law}/tip"])[:, k], lw=0.8, label=name)
        axes[k].set_ylabel(lab)
    axes[0].legend()
    axes[-1].set_xlabel("time (s)")
    fig.suptitle(f"Spin ramp 0 -> {np.asarray(s['Omega']).max():.4g} rad/s")
    fig.tight_layout()
    save_figure(fig, path, dpi=110)


def smc_table(s) -> pd.DataFrame:
    """Settling time, peaks and control energy of the smart-beam SMC against the LQR."""
    import pandas as pd

    rows = []
    for law in ("smc", "lqr"):
        tip, u = np.asarray(s[f"{law}/tip"]), np.asarray(s[f"{law}/u"])
        rows.append({"controller": law.upper(), "settling_time_s": float(s[f"{law}/settling_time"]),
                     "max_tip_y_mm": 1e3 * np.abs(tip[:, 0]).max(), "max_tip_z_mm": 1e3 * np.abs(tip[:, 1]).max(),
                     "max_voltage_V": float(np.abs(u).max()), "control_energy_V2s": float(s[f"{law}/control_energy"]),
                     "final_tip_mm": 1e3 * float(np.abs(tip[-1, :2]).max())})
    return pd.DataFrame(rows)


def fig_smc_vs_lqr(s, path) -> None:
    """Tip deflections and voltages of the smart-beam SMC and LQR under saturation."""
    t = np.asarray(s["t"])
    fig, axes = plt.subplots(3, 1, figsize=(7, 8), sharex=True)
    for law in ("smc", "lqr"):
        tip, u = np.asarray(s[f"{law}/tip"]), np.asarray(s[f"{law}/u"])
        axes[0].plot(t, 1e3 * tip[:, 0], lw=0.8, label=law.upper())
        axes[1].plot(t, 1e3 * tip[:, 1], lw=0.8, label=law.upper())
        axes[2].plot(t, u[:, 0], lw=0.8, label=f"{law.upper()} actuator 1")
        axes[2].plot(t, u[:, 1], lw=0.8, ls="--", label=f"{law.upper()} actuator 2")
    axes[0].set_ylabel("tip y (mm)")
    axes[1].set_ylabel("tip z (mm)")
    axes[2].set_ylabel("voltage (V)")
    axes[2].set_xlabel("time (s)")
    axes[0].legend()
    axes[2].legend(fontsize=7)
    fig.suptitle("Sliding-mode control vs LQR under +-1000 V saturation")
    fig.tight_layout()
    save_figure(fig, path, dpi=110)


# --- the studies of the PPF cases (4.3.2.1-4.3.2.3) --------------------------------------------
def ppf_gap_tables(study: dict, book: dict, window: float) -> tuple[pd.DataFrame, pd.DataFrame]:
    """(damping table, random table) of stages.smart_beam.ppf_gap_study, long form with ``book``
    and ``rel_error``.

    Damping table (4.3.2.1), per damping model: the open-loop damping ratio and decay rate of each
    retained mode, the PPF gains, the closed loop's largest real eigenvalue, the peak tip deflections
    and the envelope reduction over the last ``window`` s of the impulse case (open and closed
    loop, y and z; ``book["impulse"]``), the peak voltage.  Random table (4.3.2.2), per damping
    model, load bandwidth, direction, measure and output: open and closed loop and the reduction
    ``100 (1 - closed / open)`` averaged over the seeds, with its extremes (``book["random_reduction_pct"]``).
    """
    import pandas as pd

    t = study["t"]
    bi = book["impulse"]
    rows = []
    for model, r in study["damping"].items():

        def add(quantity, value, loop="", direction="", bk=None, units="", model=model):
            rows.append({"damping_model": model, "loop": loop, "direction": direction, "quantity": quantity,
                         "units": units, "value": float(value), "book": np.nan if bk is None else bk,
                         "rel_error": np.nan if bk is None else (float(value) - bk) / bk})

        lam = r["lam"]
        zeta = -lam.real / np.abs(lam)
        for k in range(lam.size):
            add(f"zeta_mode_{k + 1}", zeta[k], "open", units="1")
            add(f"decay_rate_mode_{k + 1}", -lam[k].real, "open", units="1/s")
        for k, g in enumerate(r["G"]):
            add(f"G_{k + 1}", g, "closed", units="V/V")
        add("max_real_eig", r["max_real_eig"], "closed", units="1/s")
        for loop in ("open", "closed"):
            y = r[loop]
            for k, d in enumerate(("y", "z")):
                b = bi.get(loop, {}).get(d, {})
                add("max_deflection_mm", 1e3 * np.abs(y[:, k]).max(), loop, d, b.get("max_deflection_mm"), "mm")
                add("reduction_50s_pct", 100 * envelope_reduction(t, y[:, k], window), loop, d,
                    b.get("reduction_50s_pct"), "%")
        add("peak_voltage", np.abs(r["voltage"]).max(), "closed", units="V")
    damping_df = pd.DataFrame(rows)

    bk = book.get("random_reduction_pct")
    rows = []
    for case in study["random"]:
        for (meas, qn), seeds in case["measures"].items():
            scale, units = _TIP_UNITS[qn]
            v = []
            for o, c in seeds:
                o, c = scale * o, scale * c
                v.append((o, c, 100 * (1 - c / o)))
            v = np.array(v)
            red = v[:, 2].mean()
            fc = case["band_hz"]
            rows.append({"damping_model": case["damping_model"], "bandwidth": case["bandwidth"],
                         "band_hz": np.nan if fc is None else fc, "direction": case["direction"], "measure": meas,
                         "quantity": qn, "units": units, "open": v[:, 0].mean(), "closed": v[:, 1].mean(),
                         "reduction_pct": red, "reduction_min_pct": v[:, 2].min(), "reduction_max_pct": v[:, 2].max(),
                         "n_seeds": len(v), "book": np.nan if bk is None else bk,
                         "rel_error": np.nan if bk is None else (red - bk) / bk})
    return damping_df, pd.DataFrame(rows)


def ramp_gap_table(cases: list) -> pd.DataFrame:
    """Long table (damping_model, zeta_c, t_ramp_s, controller, quantity, value, units) of
    stages.smart_beam_ramp.ramp_gap_study (4.3.2.3): per case the largest error of the interpolated
    filter tuning (%) and the ratio of the scheduled gains at the top of the grid to those at rest;
    per ramp the settling times of y, z and torsion of each law and its peak voltage, the scheduled
    minus the invariable settling time, and whether the scheduled PPF settles first (1: it does or
    is the only one to settle within ramp.t_end, 0: the invariable one does, NaN: neither settles)."""
    import pandas as pd

    rows = []

    def add(model, zc, tr, ctrl, qty, val, units):
        rows.append({"damping_model": model, "zeta_c": zc, "t_ramp_s": tr, "controller": ctrl, "quantity": qty,
                     "value": float(val), "units": units})

    for case in cases:
        model, zc, G = case["damping_model"], case["zeta_c"], case["G"]
        add(model, zc, np.nan, "variable", "interp_freq_error_max_pct", 100 * case["interp_freq_error_max"], "%")
        for j in range(G.shape[1]):
            add(model, zc, np.nan, "variable", f"G_{j + 1}_ratio_end_to_rest", G[-1, j] / G[0, j], "1")
        for run in case["ramps"]:
            tr = run["t_ramp"]
            ts = {}
            for name, law in run["laws"].items():
                for qn, val in zip(TIP, law["settling"]):
                    ts[name, qn] = val
                    add(model, zc, tr, name, f"settling_{qn}_s", val, "s")
                if law["peak_voltage"] is not None:
                    add(model, zc, tr, name, "peak_voltage", law["peak_voltage"], "V")
            for qn in TIP:
                v, i = ts["variable", qn], ts["invariable", qn]
                add(model, zc, tr, "variable", f"settling_{qn}_variable_minus_invariable_s", v - i, "s")
                first = np.nan if np.isnan(v) and np.isnan(i) else float(np.isnan(i) or (not np.isnan(v) and v < i))
                add(model, zc, tr, "variable", f"variable_settles_first_{qn}", first, "1")
    return pd.DataFrame(rows)


def ppf_erratum_tables(readings: list, rule: dict, cases: dict, gains: list, ratios: dict,
                       book: dict) -> dict:
    """The evidence tables of the 4.3.2 PPF parameters (stages.smart_beam_errata), long form with
    ``book`` and ``rel_error`` where the book prints the value:

    * ``readings``: per reading of the beam, its critical speed, frequencies at rest, at the book's
      1.2 pi rad/s (NaN: divergent there) and at the speed where f1 is the book's first filter
      frequency (sqrt(K_c1) / 2 pi), against the printed vector [0.32, 1.78, 1.78, 3.04, 7.32] Hz;
    * ``rule``: the book's K_c = (2 pi f)^2, C_c = 2 zeta_c 2 pi f on its printed vector against its
      printed design K_c, C_c (``rounding``: what +-0.005 Hz of the printed f moves them by);
    * ``cases``: the PPF design and impulse case at the run speed and at the f1 speed;
    * ``book_gains``: the book's printed design K_c, C_c and common multiples of its G on this model,
      and per filter the ratio of the book's G to this model's DE gain (``ratios``: speed -> array)."""
    import pandas as pd

    p = book["ppf"]
    fvec = np.asarray(p["frequencies_hz_at_1_2pi"], float)
    rows = []
    for r in readings:
        base = {"reading": r["reading"], "description": r["description"]}
        rows.append({**base, "quantity": "Omega_critical", "mode": 0, "value": r["Omega_critical"], "unit": "rad/s",
                     "book": np.nan})
        rows.append({**base, "quantity": "Omega_critical_over_book_speed", "mode": 0,
                     "value": r["Omega_critical"] / p["Omega_rad_s"], "unit": "1", "book": np.nan})
        rows.append({**base, "quantity": "Omega_f1", "mode": 1, "value": r["Omega_f1"], "unit": "rad/s",
                     "book": np.nan})
        for q, key in (("f_rest", "f_rest_hz"), ("f_book_speed", "f_book_speed_hz"), ("f_at_f1_speed", "f_at_f1_speed_hz")):
            for i, v in enumerate(r[key]):
                rows.append({**base, "quantity": q, "mode": i + 1, "value": v, "unit": "Hz",
                             "book": fvec[i] if q != "f_rest" else np.nan})
    rd = pd.DataFrame(rows)
    rd["rel_error"] = (rd["value"] - rd["book"]) / rd["book"].abs()
    rows = []
    for q in ("Kc", "Cc"):
        for i, v in enumerate(rule[q]):
            b = p["design"][q][i]
            rows.append({"speed": "design", "quantity": q, "mode": i + 1, "frequency_hz": fvec[i], "value": v,
                         "unit": "1/s^2" if q == "Kc" else "1/s", "book": b, "rel_error": (v - b) / b,
                         "rounding": rule[f"{q}_rounding"][i]})
    ru = pd.DataFrame(rows)
    rows = []
    for name, c in cases.items():
        base = {"case": name, "Omega": c["Omega"]}
        speed = "rest" if name == "rest" else "design"
        for q in ("Kc", "Cc", "G"):
            for i, v in enumerate(c[q]):
                b = p[speed][q][i]
                rows.append({**base, "quantity": q, "mode": i + 1, "value": v, "book": b})
        for i, v in enumerate(c["frequency_hz"]):
            rows.append({**base, "quantity": "frequency_hz", "mode": i + 1, "value": v,
                         "book": fvec[i] if speed == "design" else np.nan})
        imp = book["impulse"]
        bk = {"open_max_y_mm": imp["open"]["y"]["max_deflection_mm"], "open_max_z_mm": imp["open"]["z"]["max_deflection_mm"],
              "open_reduction_y_pct": imp["open"]["y"]["reduction_50s_pct"],
              "open_reduction_z_pct": imp["open"]["z"]["reduction_50s_pct"],
              "closed_reduction_y_pct": imp["closed"]["y"]["reduction_50s_pct"],
              "closed_reduction_z_pct": imp["closed"]["z"]["reduction_50s_pct"]}
        for q in ("max_real_eig", "peak_voltage_V", *bk):      # the book's impulse case is at the design speed
            rows.append({**base, "quantity": q, "mode": 0, "value": c[q],
                         "book": bk.get(q, np.nan) if speed == "design" else np.nan})
    ca = pd.DataFrame(rows)
    ca["rel_error"] = (ca["value"] - ca["book"]) / ca["book"].abs()
    rows = []
    for g in gains:
        for q in ("stable", "max_real_eig", "peak_voltage_V", "closed_reduction_y_pct", "closed_reduction_z_pct"):
            b = {"closed_reduction_y_pct": book["impulse"]["closed"]["y"]["reduction_50s_pct"],
                 "closed_reduction_z_pct": book["impulse"]["closed"]["z"]["reduction_50s_pct"]}.get(q, np.nan)
            rows.append({"case": "book_design_set", "scale": g["scale"], "Omega": g["Omega"], "quantity": q, "mode": 0,
                         "value": float(g.get(q, np.nan)), "book": b})
    for speed, rat in ratios.items():
        for i, v in enumerate(rat):
            rows.append({"case": f"gain_ratio_{speed}", "scale": np.nan, "Omega": np.nan,
                         "quantity": "G_book_over_G_model", "mode": i + 1, "value": float(v), "book": np.nan})
        rows.append({"case": f"gain_ratio_{speed}", "scale": np.nan, "Omega": np.nan, "quantity": "ratio_spread_max_over_min",
                     "mode": 0, "value": float(np.max(rat) / np.min(rat)), "book": np.nan})
    gb = pd.DataFrame(rows)
    gb["rel_error"] = (gb["value"] - gb["book"]) / gb["book"].abs()
    return {"readings": rd, "rule": ru, "cases": ca, "book_gains": gb}
