"""Figures 6.2-6.7 (the H-infinity simulations of the lost section 6.2.2; content and captions
are this project's, defined in workflow/rules/attitude_hinf.smk) and the hub-plate tables."""
from __future__ import annotations

from typing import TYPE_CHECKING

import textwrap

import numpy as np

from ..io.figures import pyplot, save_figure

if TYPE_CHECKING:  # imported where used: a rule job imports only what it runs
    import pandas as pd

FIGURES = ("fig_6_2", "fig_6_3", "fig_6_4", "fig_6_5", "fig_6_6", "fig_6_7")


def _g(art, key):
    return np.asarray(art[key])


def fig_hub_slew(sim, caption, path, prov=None):
    """Fig 6.2: hub-plate 10 deg slew: hub angle vs target, hub rate, torque."""
    plt = pyplot()
    t = _g(sim, "slew/t")
    fig, ax = plt.subplots(3, 1, figsize=(6.4, 7.2), sharex=True)
    ax[0].plot(t, np.degrees(_g(sim, "slew/theta")), label="actual")
    ax[0].axhline(np.degrees(float(sim["slew/target"])), color="k", ls="--", lw=0.8, label="target")
    ax[0].set_ylabel("hub angle (deg)")
    ax[0].legend()
    ax[1].plot(t, np.degrees(_g(sim, "slew/rate")))
    ax[1].set_ylabel("hub rate (deg/s)")
    ax[2].plot(t, _g(sim, "slew/torque"))
    ax[2].set_ylabel("torque (N m)")
    ax[2].set_xlabel("t (s)")
    fig.suptitle(textwrap.fill(caption, 80), fontsize=9)
    fig.tight_layout()
    save_figure(fig, path, **(prov or {}))


def fig_hub_vibration(sim, caption, path, prov=None):
    """Fig 6.3: plate-tip flexural displacement and root strain during the slew."""
    plt = pyplot()
    t = _g(sim, "slew/t")
    fig, ax = plt.subplots(2, 1, figsize=(6.4, 5.2), sharex=True)
    ax[0].plot(t, 1e3 * _g(sim, "slew/tip"))
    ax[0].set_ylabel("tip displacement (mm)")
    ax[1].plot(t, 1e6 * _g(sim, "slew/strain"))
    ax[1].set_ylabel("root strain (µε)")
    ax[1].set_xlabel("t (s)")
    fig.suptitle(textwrap.fill(caption, 80), fontsize=9)
    fig.tight_layout()
    save_figure(fig, path, **(prov or {}))


def fig_hub_disturbance(sim, caption, path, prov=None):
    """Fig 6.4: hub-plate at rest under a disturbance-torque pulse."""
    plt = pyplot()
    t = _g(sim, "disturbance/t")
    fig, ax = plt.subplots(3, 1, figsize=(6.4, 7.2), sharex=True)
    ax[0].plot(t, np.degrees(_g(sim, "disturbance/error")))
    ax[0].set_ylabel("hub angle error (deg)")
    ax[1].plot(t, _g(sim, "disturbance/torque"), label="control")
    ax[1].plot(t, _g(sim, "disturbance/disturbance"), "--", label="disturbance")
    ax[1].set_ylabel("torque (N m)")
    ax[1].legend()
    ax[2].plot(t, 1e3 * _g(sim, "disturbance/tip"))
    ax[2].set_ylabel("tip displacement (mm)")
    ax[2].set_xlabel("t (s)")
    fig.suptitle(textwrap.fill(caption, 80), fontsize=9)
    fig.tight_layout()
    save_figure(fig, path, **(prov or {}))


def fig_sc_attitude(sim_c, sim_tv, caption, path, prov=None):
    """Fig 6.5: spacecraft Euler angles (3-2-1), wings held (constant design) and turning (robust)."""
    plt = pyplot()
    fig, ax = plt.subplots(3, 1, figsize=(6.4, 7.2), sharex=True)
    target = np.degrees(_g(sim_c, "main/target_euler"))
    for k, name in enumerate(("roll", "pitch", "yaw")):
        ax[k].plot(_g(sim_c, "main/t"), np.degrees(_g(sim_c, "main/euler")[:, k]), label="wings held, constant design")
        ax[k].plot(_g(sim_tv, "main/t"), np.degrees(_g(sim_tv, "main/euler")[:, k]), label="wings turning, robust design")
        ax[k].axhline(target[k], color="k", ls="--", lw=0.8, label="target")
        ax[k].set_ylabel(f"{name} (deg)")
    ax[0].legend(fontsize=7)
    ax[2].set_xlabel("t (s)")
    fig.suptitle(textwrap.fill(caption, 80), fontsize=9)
    fig.tight_layout()
    save_figure(fig, path, **(prov or {}))


def fig_sc_torque_tip(sim_tv, caption, path, prov=None):
    """Fig 6.6: wings turning: torques and wing-tip displacements, robust vs nominal design
    (with the disturbance pulse)."""
    plt = pyplot()
    fig, ax = plt.subplots(4, 1, figsize=(6.4, 8.4), sharex=True)
    for grp, ls, lab in (("main", "-", "robust"), ("nominal_design", "--", "constant (nominal) design")):
        t = _g(sim_tv, f"{grp}/t")
        U = _g(sim_tv, f"{grp}/torque")
        for k in range(3):
            ax[k].plot(t, U[:, k], ls, label=lab)
        tip = _g(sim_tv, f"{grp}/tip")
        ax[3].plot(t, 1e3 * np.abs(tip).max(axis=1), ls, label=lab)
    for k, a in enumerate("xyz"):
        ax[k].set_ylabel(f"torque {a} (N m)")
    ax[0].legend(fontsize=7)
    ax[3].set_ylabel("max |wing tip| (mm)")
    ax[3].set_xlabel("t (s)")
    fig.suptitle(textwrap.fill(caption, 80), fontsize=9)
    fig.tight_layout()
    save_figure(fig, path, **(prov or {}))


def fig_frozen(design_tv, caption, path, prov=None):
    """Fig 6.7: frozen-wing-angle check of both designs: closed-loop H-infinity norm and the
    spectral abscissa against gamma."""
    plt = pyplot()
    fig, ax = plt.subplots(2, 1, figsize=(6.4, 5.6), sharex=True)
    for grp, lab in (("frozen/robust", "robust design"), ("frozen/nominal", "constant design")):
        g = _g(design_tv, f"{grp}/gamma_deg")
        ax[0].plot(g, _g(design_tv, f"{grp}/norm"), label=lab)
        ax[1].plot(g, _g(design_tv, f"{grp}/abscissa"), label=lab)
    ax[0].set_ylabel("closed-loop ||T_zw||∞")
    ax[1].set_ylabel("max Re(pole) (1/s)")
    ax[1].set_xlabel("frozen wing angle γ (deg)")
    ax[0].legend(fontsize=7)
    fig.suptitle(textwrap.fill(caption, 80), fontsize=9)
    fig.tight_layout()
    save_figure(fig, path, **(prov or {}))


def convergence_table(rows) -> pd.DataFrame:
    import pandas as pd

    return pd.DataFrame(rows, columns=["n_length", "n_width", "mode", "frequency_hz", "euler_bernoulli_hz",
                                       "euler_bernoulli_beam_hz", "rel_to_finest"])
