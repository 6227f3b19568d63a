"""Figures of the testbed twin: Fig 7.1 (the twin's signal chain as a block diagram) and
Figs 7.4-7.28 (book 7.3-7.4.3)."""
from __future__ import annotations

import numpy as np

from ..io.figures import plt, save_figure
from .coupling import overlay

__all__ = ["block_diagram", "figures", "sensitivity_table", "sensitivity_figure", "oscillation_windows",
           "voltage_bound_figure"]

R2D = 180 / np.pi


def block_diagram(path, cfg: dict, config=None, inputs=None) -> None:
    """Fig 7.1 (the book's is a schematic of the hardware): the twin's signal chain."""
    i = cfg["instruments"]
    fig, ax = plt.subplots(figsize=(10, 4.6))
    ax.set_xlim(0, 10)
    ax.set_ylim(0, 5)
    ax.axis("off")
    boxes = {
        "ctl": (0.1, 2.0, 2.5, 1.0, f"controller @ {cfg['sample_rate_hz']:g} Hz\nSMC (6.53) + PPF (6.59-6.60)\n"
                                    "or open-loop torque"),
        "wheel": (3.2, 2.9, 2.6, 0.8, f"wheel: delay {i['wheel']['delay_steps']} samples,\n"
                                      f"+-{i['wheel']['torque_limit']} N m, lag {i['wheel']['time_constant']} s,"
                                      f" {i['wheel']['h_max']} N m s"),
        "amp": (3.2, 1.3, 2.6, 0.8, f"D/A -> amplifier x{i['amplifier']['gain']:g}\n"
                                    f"clip {list(i['amplifier']['v_limits'])} V"),
        "plant": (6.6, 2.0, 2.3, 1.0, "hub-plate + MFC patches\n(ZOH, exact between samples)\n+ air drag"),
        "fog": (6.4, 4.1, 2.8, 0.7, f"FOG {i['fog']['scale_factor_mV_per_dps']} mV/(deg/s): SF error,\n"
                                    f"bias, noise -> A/D {i['adc']['bits']} bit"),
        "gauge": (6.4, 0.1, 2.8, 0.7, f"gauge GF {i['strain']['gauge_factor']}, 1/4 bridge,\n"
                                      f"MP30 x{i['strain']['amplifier_gain']:g}, noise -> A/D"),
        "lpf_r": (3.2, 4.1, 2.6, 0.7, f"Butterworth, order {i['lpf_rate']['order']}\n"
                                      f"{i['lpf_rate']['cutoff_hz']:g} Hz"),
        "lpf_s": (3.2, 0.1, 2.6, 0.7, f"Butterworth, order {i['lpf_strain']['order']}\n"
                                      f"{i['lpf_strain']['cutoff_hz']:g} Hz"),
    }
    for x, y, w, h, text in boxes.values():
        ax.add_patch(plt.Rectangle((x, y), w, h, fill=False, lw=1.2))
        ax.text(x + w / 2, y + h / 2, text, ha="center", va="center", fontsize=7.5)

    def arrow(a, b, label="", dy=0.1):
        ax.annotate("", xy=b, xytext=a, arrowprops=dict(arrowstyle="->", lw=1.0))
        if label:
            ax.text((a[0] + b[0]) / 2, (a[1] + b[1]) / 2 + dy, label, fontsize=7, ha="center")

    arrow((2.6, 2.75), (3.2, 3.3), "tau_cmd")
    arrow((2.6, 2.25), (3.2, 1.7), "V_cmd", dy=-0.25)
    arrow((5.8, 3.3), (6.6, 2.75), "tau_w")
    arrow((5.8, 1.7), (6.6, 2.25), "V", dy=-0.25)
    arrow((7.75, 3.0), (7.75, 4.1), "omega")
    arrow((7.75, 2.0), (7.75, 0.8), "root strain")
    arrow((6.4, 4.45), (5.8, 4.45))
    arrow((6.4, 0.45), (5.8, 0.45))
    arrow((3.2, 4.45), (1.35, 3.0), "omega_f, theta_m = int omega", dy=0.25)
    arrow((3.2, 0.45), (1.35, 2.0), "eps_f", dy=-0.3)
    ax.set_title("Fig 7.1 (twin) Signal chain of the testbed twin", fontsize=10)
    save_figure(fig, path, config=config, inputs=inputs)


def figures(sims: dict, out: dict, config=None, inputs=None) -> None:
    kw = dict(config=config, inputs=inputs)
    g = lambda c, k: np.asarray(sims[c][k])  # noqa: E731
    t = lambda c: g(c, "t")  # noqa: E731
    block_diagram(out["fig_7_1"], config, **kw)

    def ser(cases, key, scale=1.0, labels=None, col=None):
        styles = ["-", "--", ":", "-."]
        res = []
        for j, c in enumerate(cases):
            y = g(c, key)
            if col is not None:
                y = y[:, col]
            res.append((t(c), scale * y, (labels or cases)[j], styles[j % 4]))
        return res

    # 7.3: bang-bang vs shaped
    fig, axes = plt.subplots(1, 2, figsize=(9, 3.2))
    for ax, c, lab in zip(axes, ("bang_bang", "shaped"), ("(a) bang-bang", "(b) shaped input")):
        ax.plot(t(c), g(c, "tau_cmd"), lw=1.1)
        ax.set_ylim(-0.11, 0.11)
        ax.set_xlabel("time (s)")
        ax.set_ylabel("torque (N m)")
        ax.set_title(lab, fontsize=9)
        ax.grid(alpha=0.3)
    fig.suptitle("Fig 7.4 Commanded hub torque", fontsize=10)
    fig.tight_layout()
    save_figure(fig, out["fig_7_4"], **kw)
    for fig_id, raw, filt, scale, ylabel, title in (
            ("fig_7_5", "rate_raw", "rate_filt", R2D, "angular velocity (deg/s)", "Fig 7.5 FOG rate (bang-bang)"),
            ("fig_7_6", "strain_raw", "strain_filt", 1e6, "micro strain", "Fig 7.6 Root strain (bang-bang)")):
        fig, axes = plt.subplots(1, 2, figsize=(9, 3.2))
        for ax, k, lab in zip(axes, (raw, filt), ("(a) before filtering", "(b) after filtering")):
            ax.plot(t("bang_bang"), scale * g("bang_bang", k), lw=0.8)
            ax.set_xlabel("time (s)")
            ax.set_ylabel(ylabel)
            ax.set_title(lab, fontsize=9)
            ax.grid(alpha=0.3)
        fig.suptitle(title, fontsize=10)
        fig.tight_layout()
        save_figure(fig, out[fig_id], **kw)
    bs, lab = ("bang_bang", "shaped"), ["unshaped", "shaped"]
    overlay(out["fig_7_7"], ser(bs, "tau_wheel", labels=lab), "torque (N m)", "Fig 7.7 Wheel torque (actual)", **kw)
    overlay(out["fig_7_8"], ser(bs, "rate_filt", R2D, lab), "angular velocity (deg/s)",
            "Fig 7.8 Hub angular velocity (filtered FOG)", **kw)
    overlay(out["fig_7_9"], ser(bs, "angle_meas", R2D, lab), "attitude angle (deg)",
            "Fig 7.9 Hub attitude angle (FOG integral)", **kw)
    overlay(out["fig_7_10"], ser(bs, "strain_filt", 1e6, lab), "micro strain", "Fig 7.10 Root strain (filtered)",
            **kw)
    # 7.4: SMC vs SMC + PPF
    sp, lab = ("smc", "smc_ppf"), ["sliding mode control", "coupling control"]
    overlay(out["fig_7_11"], ser(sp, "s", labels=lab), "s (rad/s)", "Fig 7.11 Sliding manifold", **kw)
    overlay(out["fig_7_12"], ser(sp, "tau_wheel", labels=lab), "torque (N m)", "Fig 7.12 Wheel torque",
            zoom=(5.0, 20.0), **kw)
    overlay(out["fig_7_13"], ser(sp, "rate_filt", R2D, lab), "angular velocity (deg/s)",
            "Fig 7.13 Hub angular velocity (filtered FOG)", zoom=(5.0, 20.0), **kw)
    overlay(out["fig_7_14"], ser(sp, "angle_meas", R2D, lab), "attitude angle (deg)", "Fig 7.14 Hub angle", **kw)
    overlay(out["fig_7_15"], ser(sp, "strain_filt", 1e6, lab), "micro strain", "Fig 7.15 Root strain", **kw)
    overlay(out["fig_7_16"], ser(("smc_ppf",), "V", col=0, labels=[""]), "voltage (V)",
            "Fig 7.16 Piezo control voltage", **kw)
    lam = ("lambda_0.2", "lambda_0.1", "lambda_0.05")
    ll = ["lambda = 0.2", "lambda = 0.1", "lambda = 0.05"]
    overlay(out["fig_7_17"], ser(lam, "s", labels=ll), "s (rad/s)", "Fig 7.17 Sliding manifold, lambda study", **kw)
    overlay(out["fig_7_18"], ser(lam, "tau_wheel", labels=ll), "torque (N m)", "Fig 7.18 Wheel torque, lambda study",
            **kw)
    overlay(out["fig_7_19"], ser(lam, "rate_filt", R2D, ll), "omega_y (deg/s)",
            "Fig 7.19 Angular velocity, lambda study", **kw)
    overlay(out["fig_7_20"], ser(lam, "angle_meas", R2D, ll), "angle (deg)", "Fig 7.20 Hub angle, lambda study", **kw)
    overlay(out["fig_7_21"], ser(lam, "strain_filt", 1e6, ll), "micro strain", "Fig 7.21 Root strain, lambda study",
            **kw)
    overlay(out["fig_7_22"], ser(lam, "V", col=0, labels=ll), "voltage (V)", "Fig 7.22 Piezo voltage, lambda study",
            **kw)
    iv, lab = ("ideal_smc_ppf", "smc_ppf"), ["simulation (ideal)", "experiment (twin)"]
    overlay(out["fig_7_23"], ser(iv, "s", labels=lab), "s (rad/s)", "Fig 7.23 Sliding manifold", **kw)
    overlay(out["fig_7_24"], ser(iv, "tau_wheel", labels=lab), "torque (N m)", "Fig 7.24 Torques", **kw)
    overlay(out["fig_7_25"], ser(iv, "rate_filt", R2D, lab), "angular velocity (deg/s)",
            "Fig 7.25 Hub angular velocity", **kw)
    overlay(out["fig_7_26"], ser(iv, "angle_meas", R2D, lab), "angle (deg)", "Fig 7.26 Hub angle", **kw)
    overlay(out["fig_7_27"], ser(iv, "strain_filt", 1e6, lab), "micro strain", "Fig 7.27 Root strain", **kw)
    th0 = {c: np.radians(config["cases"][c]["theta0_deg"]) for c in iv}
    mrp = [(t(c), np.tan((th0[c] - g(c, "angle_meas")) / 4), lb, st) for c, lb, st in zip(iv, lab, ("-", "--"))]
    overlay(out["fig_7_28"], mrp, "MRP", "Fig 7.28 MRP of the attitude error", **kw)


RESIDUAL = "root_strain_p2p_after_microstrain"


def sensitivity_table(grid, reference: str = "bang_bang"):
    """The grid rows of the 7.3 sensitivity runs plus summary rows (``frequency_scale`` NaN): per
    case and damping (and over every damping, ``zeta`` NaN) the worst residual strain over the
    frequency range, and its ratio to the ``reference`` case's worst over the same plants."""
    import pandas as pd

    res = grid[grid["metric"] == RESIDUAL]
    rows = []
    for z in [*sorted(res["zeta"].unique()), None]:
        sub = res if z is None else res[res["zeta"] == z]
        worst = sub.groupby("case")["value"].max()
        for case, w in worst.items():
            base = {"case": case, "frequency_scale": float("nan"), "zeta": float("nan") if z is None else z}
            rows.append({**base, "metric": f"worst_{RESIDUAL}", "value": w, "unit": "1e-6"})
            if reference in worst:
                rows.append({**base, "metric": f"worst_{RESIDUAL}_ratio_to_{reference}", "value": w / worst[reference],
                             "unit": "1"})
    return pd.concat([grid, pd.DataFrame(rows)], ignore_index=True)


def sensitivity_figure(grid, path, config=None, inputs=None) -> None:
    """Residual root strain over the plate-frequency scale, one panel per damping ratio."""
    res = grid[grid["metric"] == RESIDUAL]
    zetas = sorted(res["zeta"].unique())
    fig, axes = plt.subplots(1, len(zetas), figsize=(3.4 * len(zetas), 3.3), sharey=True, squeeze=False)
    styles = {"bang_bang": ("o-", "bang-bang"), "shaped": ("s-", "shaped (VA + ZVD, default)"),
              "shaped_nominal": ("^--", "shaped (VA only)")}
    for ax, z in zip(axes[0], zetas):
        for case, d in res[res["zeta"] == z].groupby("case"):
            d = d.sort_values("frequency_scale")
            st, lab = styles.get(case, (".-", case))
            ax.semilogy(d["frequency_scale"], d["value"], st, ms=3.5, lw=1.0, label=lab)
        ax.axvline(1.0, color="0.6", lw=0.8)
        ax.set_xlabel("plate frequency / design frequency")
        ax.set_title(f"plate damping {z:g}", fontsize=9)
        ax.grid(alpha=0.3, which="both")
    axes[0, 0].set_ylabel("residual root strain p2p (micro strain)")
    axes[0, 0].legend(fontsize=7)
    fig.suptitle("7.3 torques on off-design plates (designed on scale 1)", fontsize=10)
    fig.tight_layout()
    save_figure(fig, path, config=config, inputs=inputs)


def oscillation_windows(sims: dict, period: float, window: float, t_end: float):
    """Root-strain oscillation (``root_strain_oscillation_during_microstrain``'s reading: filtered
    strain minus its one-period moving average, peak-to-peak) in consecutive windows of
    ``window`` s from 0 to ``t_end``, per case of ``sims`` ({case: data with t, strain_filt})."""
    import pandas as pd

    from ..control import metrics as mt

    rows = []
    for case, d in sims.items():
        t, ue = np.asarray(d["t"]), 1e6 * np.asarray(d["strain_filt"])
        for a in np.arange(0.0, t_end - 1e-9, window):
            b = min(a + window, t_end)
            rows.append({"case": case, "t0_s": a, "t1_s": b, "metric": "root_strain_oscillation_microstrain",
                         "value": mt.oscillation_p2p_in_window(t, ue, a, b, period), "unit": "1e-6"})
    table = pd.DataFrame(rows)
    cases = list(sims)
    if len(cases) == 2:
        a, b = (table[table["case"] == c].reset_index(drop=True) for c in cases)
        ratio = a[["t0_s", "t1_s"]].assign(case=f"{cases[1]}/{cases[0]}", metric="root_strain_oscillation_ratio",
                                           value=b["value"] / a["value"], unit="1")
        table = pd.concat([table, ratio[table.columns]], ignore_index=True)
    return table


def voltage_bound_figure(hist: dict, v_limits, t_max: float, path, config=None, inputs=None) -> None:
    """The 7.4 patch-voltage bound (stages.testbed.voltage_bound_study): (a) the root-strain
    oscillation over [0, t_max] s without voltage, with the designed PPF (idealised loop) and with
    each hold's best voltage; (b) those voltages against the amplifier's limits."""
    t = hist["t"]
    m = t <= t_max
    fig, (a, b) = plt.subplots(2, 1, figsize=(7.0, 5.6), sharex=True)
    a.plot(t[m], 1e6 * hist["without"][m], "k-", lw=1.0, label="attitude control alone (no voltage)")
    a.plot(t[m], 1e6 * hist["ppf"][m], "--", color="0.5", lw=1.0, label="designed PPF (idealised)")
    for hold, osc in hist["best"].items():
        line, = a.plot(t[m], 1e6 * osc[m], lw=0.9, label=f"best voltage, held {hold:g} s")
        v = hist["voltage"][hold]
        b.step(t[:-1][m[:-1]], v[m[:-1]], where="post", lw=0.9, color=line.get_color(), label=f"held {hold:g} s")
    a.set_ylabel("root strain oscillation (micro strain)")
    a.set_title("(a) strain minus its one-period moving average", fontsize=9)
    a.legend(fontsize=7)
    for lim in v_limits:
        b.axhline(lim, color="0.6", lw=0.8, ls=":")
    b.set_xlabel("t (s)")
    b.set_ylabel("patch voltage (V)")
    b.set_title("(b) the best voltage within the amplifier's limits (dotted)", fontsize=9)
    b.legend(fontsize=7, ncol=2)
    for ax in (a, b):
        ax.grid(alpha=0.3)
    fig.suptitle("7.4: what the patch could do knowing the torque in advance (60 deg slew, SMC alone's torque)",
                 fontsize=10)
    fig.tight_layout()
    save_figure(fig, path, config=config, inputs=inputs)
