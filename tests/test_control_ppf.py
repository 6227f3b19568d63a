"""Gain-scheduled PPF (book 4.3): compensator follows the structure, PPF polarity adds
damping, differential evolution converges (seeded) to a stable design or fails loudly."""

import numpy as np
import pytest
import yaml

from flexsc.control.ppf import optimise_ppf_gains, ppf_closed_loop
from flexsc.reports.smart_beam import ppf_tables
from flexsc.stages.smart_beam import _ppf_setup, ppf_data, ppf_simulations
from flexsc.control.lqr import energy_weight
from flexsc.io.config import smart_beam_section


@pytest.fixture(scope="module")
def cfg(root):
    c = smart_beam_section(yaml.safe_load(open(root / "config" / "config.yaml")))
    c["n_elements"] = 16
    c["ppf"]["de"] = {"seed": 1, "popsize": 6, "maxiter": 200, "tol": 1e-4}
    c["sim"]["t_end"] = 20.0
    c["sim"]["dt"] = 0.02
    return c


@pytest.fixture(scope="module")
def setup(cfg):
    return _ppf_setup(cfg)


@pytest.mark.parametrize("tune_to", ["patched", "bare"])
def test_compensator_follows_structure_and_speed_below_critical(cfg, tune_to):
    """K_c = omega_i^2, C_c = 2 zeta_c omega_i of the modes ``ppf.tune_to`` names: the design model's
    (patched) or the bare host beam's, the latter checked against a dense eigensolution of the bare
    beam's quadratic problem at the run speed."""
    import scipy.linalg as la

    c = {**cfg, "ppf": {**cfg["ppf"], "tune_to": tune_to}}
    sb, rm, Om, Om_c, replaced, Ta, Ts, Kc, Cc, D, acts, sens = _ppf_setup(c)
    assert Om < Om_c and replaced == (cfg["ppf"]["Omega_book"] >= Om_c)
    if tune_to == "patched":
        w = rm.frequency[:5]
    else:
        M, G, K = (X.toarray() for X in sb.bare.at_spin(Om, None))
        n = M.shape[0]
        A = np.block([[np.zeros((n, n)), np.eye(n)], [-la.solve(M, K), -la.solve(M, G)]])
        lam = la.eigvals(A)
        w = np.sort(lam.imag[lam.imag > 1e-6])[:5]
        assert np.abs(w / rm.frequency[:5] - 1).max() > 1e-3     # the patches do move the modes
    np.testing.assert_allclose(np.sqrt(Kc), w, rtol=1e-8)
    np.testing.assert_allclose(Cc, 2 * cfg["ppf"]["zeta_c"] * w, rtol=1e-8)


def test_ppf_polarity_adds_damping_to_mode_1(setup):
    sb, rm, Om, Om_c, replaced, Ta, Ts, Kc, Cc, D, acts, sens = setup

    def mode1_decay(g):
        A, _, _ = ppf_closed_loop(rm, Kc, Cc, np.array([g, 0, 0, 0, 0.0]), Ta, Ts)
        ev = np.linalg.eigvals(A)
        near = ev[np.argsort(np.abs(ev - rm.lam[0]))[:1]]
        return -near.real.max()

    assert mode1_decay(20.0) > 3 * mode1_decay(0.0)


def test_optimised_design_is_stable(cfg):
    data, attrs = ppf_data(cfg)
    for label in ("design", "rest"):
        d = data[label]
        assert np.all(d["closed_loop_eig"].value.real < 0)
        assert d["lyapunov_residual"].value < 1e-8
        assert np.all(d["G"].value > 0)


def test_non_converged_optimiser_raises(setup):
    sb, rm, Om, Om_c, replaced, Ta, Ts, Kc, Cc, D, acts, sens = setup
    Q = energy_weight(rm, sb.mats)
    with pytest.raises(RuntimeError, match="did not converge"):
        optimise_ppf_gains(rm, Kc, Cc, Ta, Ts, Q, 1e-8, (-2, 4), seed=0, popsize=5, maxiter=2, tol=1e-12)


def test_impulse_closed_loop_reduces_and_respects_voltage(cfg):
    data, _ = ppf_data(cfg)
    sims, _ = ppf_simulations(cfg, data["design"]["G"].value)
    raw = {c: {k: v.value for k, v in s.items()} for c, s in sims.items()}
    assert raw["impulse"]["max_imag"] < 1e-9
    imp, ran = ppf_tables(raw, cfg["sim"]["envelope_window"], {})
    red = imp.set_index(["loop", "direction"])["reduction_50s_pct"]
    assert red["closed", "z"] > red["open", "z"] + 10
    assert np.abs(raw["impulse"]["voltage"]).max() <= cfg["voltage_limit"]


def test_ppf_cost_is_the_lyapunov_trace_of_scipy(rng=None):
    """ppf_cost's inlined Bartels-Stewart solve equals scipy's solve_continuous_lyapunov (the
    speed-up must not change the design: bit for bit here, on a complex closed loop)."""
    import scipy.linalg as sla

    from flexsc.control.ppf import ppf_cost

    r = np.random.default_rng(3)
    n = 8
    A = r.standard_normal((n, n)) + 1j * r.standard_normal((n, n)) - 6.0 * np.eye(n)
    M = r.standard_normal((n, n))
    Q = M @ M.T
    Cu = r.standard_normal((2, n))
    J, mre = ppf_cost(A, Q, Cu, 0.3)
    W = Q + 0.3 * (Cu.conj().T @ Cu)
    P = sla.solve_continuous_lyapunov(A.conj().T, -W)
    assert J == float(np.real(np.trace(P)) / n)
    assert mre == float(np.linalg.eigvals(A).real.max()) < 0
    assert ppf_cost(A + 7.0 * np.eye(n), Q, Cu, 0.3)[0] == np.inf      # unstable: infinite cost


# --- the DE criterion on the balanced real form (control.ppf.real_closed_loop / real_cost) ---------
def _loop_parts(setup, cfg, Omega=None):
    """(model, Kc, Cc, Ta, Ts, Qz, r) of a design at ``Omega`` (None: the 4.3.2 speed)."""
    from flexsc.stages.smart_beam import _damped_model

    sb, rm, Om, Om_c, replaced, Ta, Ts, Kc, Cc, D, acts, sens = setup
    p = cfg["ppf"]
    m = rm if Omega is None else _damped_model(sb, Omega, p["n_pairs"], p, D, acts, sens)
    w = m.frequency[: p["n_filters"]]
    n2, nf = m.A.shape[0], len(w)
    Qz = np.zeros((n2 + 2 * nf,) * 2, dtype=complex)
    Qz[:n2, :n2] = p["q_energy"] * energy_weight(m, sb.mats)
    return m, w**2, 2 * p["zeta_c"] * w, Ta, Ts, Qz, p["r_rel"] / cfg["voltage_limit"] ** 2


def _refined_trace(A, W):
    """trace(P)/dim of A^H P + P A + W = 0 by scipy plus iterative refinement of the residual in
    extended precision (long double): the reference value of the criterion."""
    import scipy.linalg as sla

    P = sla.solve_continuous_lyapunov(A.conj().T, -W)
    Al, Wl = A.astype(np.clongdouble), W.astype(np.clongdouble)
    for _ in range(3):
        Pl = P.astype(np.clongdouble)
        R = Al.conj().T @ Pl + Pl @ Al + Wl
        Pl = Pl + sla.solve_continuous_lyapunov(A.conj().T, -R.astype(complex)).astype(np.clongdouble)
        P = Pl.astype(complex)
    return float(np.real(np.trace(Pl))) / A.shape[0]


@pytest.mark.parametrize("Omega", [None, 0.0])
def test_real_criterion_equals_the_complex_one_and_is_accurate(setup, cfg, Omega):
    """The balanced real form gives the complex criterion J = trace(P)/dim and the same stability
    margin: against an extended-precision refinement it is accurate to 1e-11, where the complex
    criterion's rounding reaches ~1e-6 at Omega = 0 (the K_c C_s ~ 1e7 block against decay rates
    ~5e-3 1/s; balancing removes it)."""
    from flexsc.control.ppf import ppf_cost, real_closed_loop, real_cost

    m, Kc, Cc, Ta, Ts, Qz, r = _loop_parts(setup, cfg, Omega)
    cost = real_cost(*real_closed_loop(m, Kc, Cc, Ta, Ts, Qz), Ta.T @ Ta, r)
    rng = np.random.default_rng(2)
    n_stable, worst = 0, 0.0
    for logg in rng.uniform(-1.0, 3.0, (25, len(Kc))):
        G = 10.0 ** logg
        A, _, Cu = ppf_closed_loop(m, Kc, Cc, G, Ta, Ts)
        Jc, mc = ppf_cost(A, Qz, Cu, r)
        Jr, mr = cost(G)
        assert abs(mr - mc) <= 1e-9 * np.abs(np.linalg.eigvals(A)).max()
        assert np.isfinite(Jr) == np.isfinite(Jc)
        if np.isfinite(Jc):
            n_stable += 1
            Je = _refined_trace(A, Qz + r * (Cu.conj().T @ Cu))
            assert abs(Jr - Je) <= 1e-11 * Je
            worst = max(worst, abs(Jc - Je) / Je)
    assert n_stable >= 5
    print(f"Omega {Omega}: complex criterion's largest relative error {worst:.1e} ({n_stable} stable gains)")


def test_de_on_the_real_criterion_returns_the_gains_of_the_complex_one(setup, cfg):
    """At spin the complex criterion's rounding is far below the DE tolerance: the DE on the real
    form takes the same path (same evaluations, same gains)."""
    m, Kc, Cc, Ta, Ts, Qz, r = _loop_parts(setup, cfg)
    n2 = m.A.shape[0]
    de = cfg["ppf"]["de"]
    kw = dict(seed=de["seed"], popsize=de["popsize"], maxiter=de["maxiter"], tol=de["tol"])
    a = optimise_ppf_gains(m, Kc, Cc, Ta, Ts, Qz[:n2, :n2], r, (-2.0, 4.0), **kw)
    b = optimise_ppf_gains(m, Kc, Cc, Ta, Ts, Qz[:n2, :n2], r, (-2.0, 4.0), criterion="complex", **kw)
    assert a["nfev"] == b["nfev"]
    np.testing.assert_allclose(a["G"], b["G"], rtol=1e-9)
    assert a["J"] == pytest.approx(b["J"], rel=1e-9)


def test_real_form_only_for_conjugate_structured_models(setup, cfg):
    from dataclasses import replace

    from flexsc.control.ppf import real_closed_loop

    m, Kc, Cc, Ta, Ts, Qz, r = _loop_parts(setup, cfg)
    assert real_closed_loop(m, Kc, Cc, Ta, Ts, Qz) is not None
    B = m.B.copy()
    B[m.n:] *= 1.0 + 1e-3j                          # no longer the conjugates of the first rows
    assert real_closed_loop(replace(m, B=B), Kc, Cc, Ta, Ts, Qz) is None
    with pytest.raises(ValueError, match="criterion"):
        optimise_ppf_gains(m, Kc, Cc, Ta, Ts, Qz[:m.A.shape[0], :m.A.shape[0]], r, (-2, 4), seed=0,
                           criterion="bogus")


def test_design_speed_readings_critical_speed_and_f1_speed(cfg):
    """The critical speed depends on K0 and K_Omega only: moving I_s (the inertia) leaves it, moving m
    does not; the f1 speed is a root of f1(Omega) = target below the critical speed."""
    from flexsc.stages.smart_beam_errata import design_speed_readings
    from flexsc.stages.smart_beam import smart_beam
    from flexsc.structures.smart_beam import spin_frequencies

    f = [0.3143, 1.78, 1.78, 3.04, 7.32]
    r = {x["reading"]: x for x in design_speed_readings(cfg, ["bare", "I_s_centroid", "printed_mass"], f)}
    assert abs(r["I_s_centroid"]["Omega_critical"] / r["bare"]["Omega_critical"] - 1) < 1e-7   # rounding of the bracketed root
    assert abs(r["I_s_centroid"]["f_rest_hz"][1] / r["bare"]["f_rest_hz"][1] - 1) > 1e-2
    assert r["printed_mass"]["Omega_critical"] < 0.95 * r["bare"]["Omega_critical"]
    Om1 = r["bare"]["Omega_f1"]
    assert 0 < Om1 < r["bare"]["Omega_critical"]
    assert abs(spin_frequencies(smart_beam(cfg).bare, Om1, 1)[0] / (2 * np.pi) - f[0]) < 1e-5
    assert np.all(np.isnan(r["bare"]["f_book_speed_hz"]))       # 1.2 pi is past the bare beam's critical speed
