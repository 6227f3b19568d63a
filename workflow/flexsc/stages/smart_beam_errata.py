"""The evidence of the 4.3.2 PPF parameters (book 4.3.2; Table 3.4, Example III): config -> typed
arguments -> the readings of the beam behind the book's design speed 1.2 pi rad/s with their
critical speeds and frequencies, the book's own rule K_c = (2 pi f)^2, C_c = 2 zeta_c 2 pi f on its
printed frequency vector, the PPF case at the speed where the book's first filter lies, and the
book's printed K_c, C_c, G run as a case on this model.  The tables are
:func:`flexsc.reports.smart_beam.ppf_erratum_tables`.
"""
from __future__ import annotations

import copy

import numpy as np
from threadpoolctl import threadpool_limits

from ..control.lti_sim import envelope_reduction, impulse_load, open_closed_responses
from ..control.ppf import ppf_closed_loop
from ..modal.spin_sweep import critical_spin_speed
from ..structures.smart_beam import spin_frequencies
from .smart_beam import _design_and_loop, _ppf_setup, smart_beam

__all__ = ["READINGS", "beam_readings", "design_speed_readings", "book_rule", "f1_speed", "ppf_case_at",
           "book_gains_case", "design_gains"]


def _bare(m: dict) -> dict:
    return m


def _set(path: str, value):
    def f(m: dict) -> dict:
        node = m
        *head, last = path.split(".")
        for k in head:
            node = node[k]
        node[last] = value(node) if callable(value) else value
        return m
    return f


def _swap_EI(m: dict) -> dict:
    b = m["beam"]
    b["EI_y"], b["EI_z"] = b["EI_z"], b["EI_y"]
    return m


def _e_along_z(m: dict) -> dict:
    b = m["beam"]
    b["e_z"], b["e_y"] = b["e_y"], 0.0
    return m


def _I_s_centroid(m: dict) -> dict:
    b = m["beam"]
    b["I_s"] = b["I_s"] + b["m"] * (b["e_y"] ** 2 + b["e_z"] ** 2)
    return m


#: the readings of the Example III beam tried against the 1.2 pi vector of 4.3.2: name ->
#: (description, uses the patches, model-config transform)
READINGS = {
    "bare": ("bare host beam, Table 3.1 Example III with the corrected m (the default)", False, _bare),
    "patched": ("beam with the default patch layout (smart_beam.patches)", True, _bare),
    "printed_mass": ("bare beam with the printed m = 0.133 kg/m", False, _set("beam.m", 0.133)),
    "patch_mass_only": ("patched beam, patch stiffness left out (E_p = 0)", True, _set("patch.E", 0.0)),
    "patch_stiffness_only": ("patched beam, patch mass left out (rho_p = 0)", True, _set("patch.rho", 0.0)),
    "patch_offset_2x": ("patched beam, surface distance doubled", True,
                        _set("patch.surface_distance", lambda n: 2 * n["surface_distance"])),
    "I_s_centroid": ("bare beam, printed I_s about the centroid (I_s + m e^2 about the shear centre)", False,
                     _I_s_centroid),
    "e_along_z": ("bare beam, eccentricity along z instead of y", False, _e_along_z),
    "swapped_EI": ("bare beam, EI_y and EI_z swapped", False, _swap_EI),
    "mesh_10": ("bare beam, 10 elements", False, _set("n_elements", 10)),
    "mesh_20": ("bare beam, 20 elements", False, _set("n_elements", 20)),
}


def _mats(model_cfg: dict, reading: str):
    _, patched, f = READINGS[reading]
    m = f(copy.deepcopy(model_cfg))
    sb = smart_beam(m)
    return sb.mats if patched else sb.bare


def _freqs(mats, Omega: float, n: int) -> np.ndarray:
    try:
        return spin_frequencies(mats, Omega, n)
    except ValueError:                              # past this reading's critical speed
        return np.full(n, np.nan)


def f1_speed(mats, f1_hz: float, Om_c: float, n: int = 1) -> float:
    """The spin speed [rad/s] below the critical speed ``Om_c`` at which the first rotating-frame
    frequency of ``mats`` is ``f1_hz`` (NaN if f1 at rest is below it)."""
    from scipy.optimize import brentq

    def g(Om):
        try:
            return spin_frequencies(mats, Om, n)[0] / (2 * np.pi) - f1_hz
        except ValueError:        # at the critical speed to rounding: f1 = 0
            return -f1_hz

    hi = (1 - 1e-6) * Om_c
    if g(0.0) <= 0 or g(hi) >= 0:
        return float("nan")
    return float(brentq(g, 0.0, hi, xtol=1e-6))


def beam_readings(model_cfg: dict, readings, Omega_book: float, f_book_hz, n: int) -> list[dict]:
    """Per reading: critical spin speed [rad/s], rotating-frame frequencies [Hz] at rest and at
    ``Omega_book`` (NaN past critical), the speed where f1 equals ``f_book_hz[0]`` and the
    frequencies there."""
    out = []
    for name in readings:
        mats = _mats(model_cfg, name)
        with threadpool_limits(limits=1, user_api="blas"):
            Om_c = critical_spin_speed(mats)
        Om1 = f1_speed(mats, float(f_book_hz[0]), Om_c)
        out.append({"reading": name, "description": READINGS[name][0], "Omega_critical": Om_c,
                    "f_rest_hz": _freqs(mats, 0.0, n) / (2 * np.pi),
                    "f_book_speed_hz": _freqs(mats, Omega_book, n) / (2 * np.pi),
                    "Omega_f1": Om1,
                    "f_at_f1_speed_hz": (_freqs(mats, Om1, n) if np.isfinite(Om1) else np.full(n, np.nan)) / (2 * np.pi)})
    return out


def design_speed_readings(cfg: dict, readings, f_book_hz) -> list[dict]:
    """:func:`beam_readings` of the smart-beam config (``ppf.Omega_book``, ``ppf.n_filters`` modes)."""
    return beam_readings({k: cfg[k] for k in ("beam", "n_elements", "patch", "patches")}, readings,
                         float(cfg["ppf"]["Omega_book"]), f_book_hz, cfg["ppf"]["n_filters"])


def book_rule(f_hz, zeta_c: float) -> dict:
    """The book's own filter rule on a printed frequency vector: K_c = (2 pi f)^2 [1/s^2] and
    C_c = 2 zeta_c 2 pi f [1/s] (4.3.2: "as a result, the stiffness matrix and damping matrix of the
    compensator are ..."), with the relative change of each over the printed rounding of f
    (+-0.005 Hz)."""
    w = 2 * np.pi * np.asarray(f_hz, dtype=float)
    return {"Kc": w**2, "Cc": 2 * zeta_c * w, "Kc_rounding": 2 * 0.005 / np.asarray(f_hz),
            "Cc_rounding": 0.005 / np.asarray(f_hz)}


def _impulse_metrics(rm, A, Bf, Cu, cfg: dict) -> dict:
    s = cfg["sim"]
    dt = s["dt"]
    n = int(round(s["t_end"] / dt))
    t = np.arange(n + 1) * dt
    f = impulse_load(n, dt, s["impulse"]["amplitude"], s["impulse"]["duration"], 1)
    yo, yc, u = (y.real for y in open_closed_responses(rm, A, Bf, Cu, f, dt))
    w = s["envelope_window"]
    out = {"peak_voltage_V": float(np.abs(u).max())}
    for k, d in enumerate(("y", "z")):
        out[f"open_max_{d}_mm"] = 1e3 * float(np.abs(yo[:, k]).max())
        out[f"open_reduction_{d}_pct"] = 100 * envelope_reduction(t, yo[:, k], w)
        out[f"closed_reduction_{d}_pct"] = 100 * envelope_reduction(t, yc[:, k], w)
    return out


def ppf_case_at(cfg: dict, Omega: float) -> dict:
    """The PPF design of 4.3.2 (filters of ``ppf.tune_to``, gains by the DE criterion of ppf_data)
    at the spin speed ``Omega`` instead of the configured one, and its impulse case (4.3.2.1)."""
    c = {**cfg, "ppf": {**cfg["ppf"], "Omega_book": float(Omega)}}
    rm, Om, res, A, Bf, Cu = _design_and_loop(c)
    sb, _, _, _, _, Ta, Ts, Kc, Cc, *_ = _ppf_setup(c)
    return {"Omega": Om, "Kc": Kc, "Cc": Cc, "G": res["G"], "frequency_hz": rm.frequency[: len(Kc)] / (2 * np.pi),
            "max_real_eig": float(res["eig"].real.max()), **_impulse_metrics(rm, A, Bf, Cu, cfg)}


def book_gains_case(cfg: dict, Kc, Cc, G, scales) -> list[dict]:
    """The book's printed compensator (``Kc``, ``Cc``, ``G`` of one speed) on this model at the run speed
    of 4.3.2 (stages.smart_beam.ppf_speed), the gains times each common factor of ``scales`` (the
    unprinted sensor/amplifier scaling): closed-loop stability and the impulse case; and, per filter,
    the ratio of the book's gain to this model's DE gain."""
    sb, rm, Om, Om_c, replaced, Ta, Ts, kc, cc, D, acts, sens = _ppf_setup(cfg)
    out = []
    for s in scales:
        A, Bf, Cu = ppf_closed_loop(rm, np.asarray(Kc, float), np.asarray(Cc, float), s * np.asarray(G, float), Ta, Ts)
        mre = float(np.linalg.eigvals(A).real.max())
        row = {"scale": float(s), "Omega": Om, "max_real_eig": mre, "stable": mre < 0}
        if mre < 0:
            row.update(_impulse_metrics(rm, A, Bf, Cu, cfg))
        out.append(row)
    return out


def design_gains(cfg: dict) -> np.ndarray:
    """This model's DE gains at the run speed of 4.3.2 (the design of ppf_data)."""
    return _design_and_loop(cfg)[2]["G"]

