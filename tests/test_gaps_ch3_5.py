"""The evidence studies of the chapter 3-5 reproduction gaps (fast versions): the damping models
and random-load readings of the PPF cases (4.3.2.1-4.3.2.2), the spin-ramp study (4.3.2.3), the
Table 3.9 variants, the linearised trade-off of the wing calibration and the robustness variants
of the input shapers (chapter 5)."""
import copy

import numpy as np
import pytest
import scipy.linalg as la
from threadpoolctl import threadpool_limits

from flexsc.control.lti_sim import random_tip_load
from flexsc.reports import smart_beam as rep
from flexsc.stages import smart_beam as stage
from flexsc.stages import smart_beam_ramp as ramp_stage
from flexsc.structures.smart_beam import (DAMPING_MODELS, complex_modal_damping, damped_model,
                                          damping_ratios, modal_damping, reduced_model, spinning_modal_damping)
from flexsc.structures.spin_ramp import project, ramp, simulate_ramp, static_tip_shape


@pytest.fixture(scope="module")
def cfg(smart_beam_cfg):
    c = copy.deepcopy(smart_beam_cfg)
    c["ppf"]["de"] = {"seed": 1, "popsize": 5, "maxiter": 200, "tol": 1e-2}
    c["sim"]["t_end"] = 6.0
    c["studies"] = {"damping_models": ["nonspinning", "complex_rate"],
                    "random": {"damping_models": ["complex_rate"], "seeds": [7], "directions": ["z", "yz"],
                               "band_limit_factor": 1.25, "transient": 2.0},
                    "ramp": {"damping_models": ["complex_rate"], "zeta_c": [0.5], "t_ramp": [3.0], "substeps": 2}}
    c["ramp"]["t_end"] = 4.0
    c["ramp"]["n_basis"] = 6
    c["ramp"]["schedule_Omega"] = [0.0, 1.5707963, 3.1415927]
    return c


@pytest.fixture(scope="module")
def sb(cfg):
    return stage.smart_beam(cfg)


def test_complex_modal_damping_sets_ratio_or_rate(sb):
    rm = reduced_model(sb, 3.0, 4)
    assert np.all(rm.lam.real == 0)
    r = complex_modal_damping(rm, 0.005)
    np.testing.assert_allclose(damping_ratios(r.lam), 0.005, rtol=1e-12)
    np.testing.assert_allclose(np.abs(r.lam), np.abs(rm.lam), rtol=1e-12)
    np.testing.assert_array_equal(r.B, rm.B)
    np.testing.assert_array_equal(r.lam[4:], r.lam[:4].conj())
    q = complex_modal_damping(rm, 0.005, "rate")
    np.testing.assert_allclose(q.lam.real, -0.005, rtol=1e-12)
    np.testing.assert_array_equal(q.lam.imag, rm.lam.imag)
    with pytest.raises(ValueError):
        complex_modal_damping(rm, 0.005, "bogus")


@pytest.mark.parametrize("rate", [False, True])
def test_spinning_modal_damping_meets_the_targets(sb, rate):
    D, c, z = spinning_modal_damping(sb.mats, 3.0, 0.005, 4, rate=rate)
    np.testing.assert_allclose(D, D.T, atol=1e-14 * np.abs(D).max())
    rm0 = reduced_model(sb, 3.0, 4)
    goal = 0.005 / np.abs(rm0.lam[:4]) if rate else 0.005
    np.testing.assert_allclose(z, goal, rtol=2e-4)
    assert np.all(c >= 0)
    # the exact reduced model with this D has the target ratios
    rm = reduced_model(sb, 3.0, 4, D=D)
    np.testing.assert_allclose(damping_ratios(rm.lam[:4]), goal, rtol=2e-4)


def test_spinning_damping_at_rest_is_the_nonspinning_one(sb):
    D, c, z = spinning_modal_damping(sb.mats, 0.0, 0.005, 4)
    D0 = modal_damping(sb.mats, 0.005)
    assert np.abs(D - D0).max() < 1e-6 * np.abs(D0).max()


def _refined_quadratic_eigenvalues(M, C, K, lam, steps=4):
    """Newton steps on the quadratic eigenproblem (lam^2 M + lam C + K) x = 0 from the dense
    eigenvalues ``lam`` of its companion matrix: the companion's norm is ~omega_max^2 (3e11 on the
    16-element beam), so its eigenvalues carry absolute errors of ~1e-8 that swamp a 1e-9 relative
    check of the lowest mode; each step uses the singular vectors of the smallest singular value
    of Q(lam) (lam <- lam - y^H Q x / y^H Q' x)."""
    out = []
    for l in lam:
        for _ in range(steps):
            Q = l * l * M + l * C + K
            U, _s, Vh = np.linalg.svd(Q)
            x, y = Vh[-1].conj(), U[:, -1]
            l = l - (y.conj() @ Q @ x) / (y.conj() @ (2 * l * M + C) @ x)
        out.append(l)
    return np.array(out)


def test_nonspinning_damping_model_against_an_independent_reference(cfg, sb):
    """damping_model nonspinning (ppf.damping_model absent): the FE model with the modal damping
    C = Phi^-T diag(2 zeta omega) Phi^-1 of the non-spinning real modes.  The reference is built
    independently of structures.smart_beam: the real modes by scipy.linalg.eig (not eigh) and
    explicit mass normalisation, C by the inverse of Phi (not M Phi diag Phi^T M), the eigenvalues
    of the spinning model by a dense eig of the first-order companion matrix refined by Newton steps
    on the quadratic problem (not the shift-invert complex modes of the reduced model).  At
    Omega = 0 every mode has the ratio zeta exactly."""
    zeta, n = cfg["ppf"]["zeta_structure"], 5
    M, G1, K0, KO = (getattr(sb.mats, k).toarray() for k in ("M", "G1", "K0", "K_Omega"))
    w2, Phi = la.eig(K0, M)
    order = np.argsort(w2.real)
    w2, Phi = w2.real[order], Phi.real[:, order]
    Phi = Phi / np.sqrt(np.einsum("ij,ij->j", Phi, M @ Phi))
    Pinv = np.linalg.inv(Phi)
    C = Pinv.T @ np.diag(2 * zeta * np.sqrt(w2)) @ Pinv
    N = M.shape[0]
    Minv = np.linalg.inv(M)
    p = {k: v for k, v in cfg["ppf"].items() if k != "damping_model"}
    D = modal_damping(sb.mats, zeta)
    for Omega in (0.0, 3.4):
        A = np.block([[np.zeros((N, N)), np.eye(N)],
                      [-Minv @ (K0 - Omega**2 * KO), -Minv @ (C + Omega * G1)]])
        ev = la.eigvals(A)
        ev = ev[ev.imag > 0]
        ev = _refined_quadratic_eigenvalues(M, C + Omega * G1, K0 - Omega**2 * KO, ev[np.argsort(ev.imag)][:n])
        for rm in (damped_model(sb, Omega, n, "nonspinning", zeta),
                   stage._damped_model(sb, Omega, n, p, D, None, None)):
            lam = rm.lam[:n]
            lam = np.where(lam.imag < 0, lam.conj(), lam)
            lam = lam[np.argsort(lam.imag)]
            np.testing.assert_allclose(lam.imag, ev.imag, rtol=1e-9)
            np.testing.assert_allclose(lam.real, ev.real, rtol=1e-6)
        if Omega == 0.0:
            np.testing.assert_allclose(damping_ratios(lam), zeta, rtol=1e-9)
            np.testing.assert_allclose(np.abs(lam), np.sqrt(w2[:n]), rtol=1e-9)
    with pytest.raises(ValueError, match="allowed"):
        damped_model(sb, 3.4, 5, "bogus", zeta)
    assert DAMPING_MODELS[0] == "nonspinning"


def test_random_tip_load_std_band_and_direction():
    f = random_tip_load(20000, 0.01, 0.01, "yz", 3, band_hz=5.0)
    assert np.all(f[:, 2] == 0)
    np.testing.assert_allclose(f[:, :2].std(axis=0), 0.01, rtol=1e-12)
    assert abs(np.corrcoef(f[:, 0], f[:, 1])[0, 1]) < 0.05
    spec = np.abs(np.fft.rfft(f[:, 1])) ** 2
    fr = np.fft.rfftfreq(20000, 0.01)
    assert spec[fr > 15].sum() < 1e-3 * spec.sum()
    w = random_tip_load(20000, 0.01, 0.01, "z", 3)
    assert np.all(w[:, 0] == 0) and np.all(w[:, 2] == 0)


def test_magnus_matches_rk45_on_a_ramp_with_ppf(sb):
    rr = project(sb.mats, 6, modal_damping(sb.mats, 0.005))
    q0 = static_tip_shape(sb.mats, sb.tip["w"], 0.02)
    Om, dOm = ramp(np.pi, 2.0)
    t = np.arange(0, 151) * 0.02
    nf = 2
    Ba = np.random.default_rng(0).standard_normal((6, nf)) * 1e-3
    Cs = np.random.default_rng(1).standard_normal((nf, 6)) * 10

    def law(Omega):
        w = np.array([1.2, 12.0]) * (1 - 0.05 * Omega)
        return w**2, w, np.array([20.0, 40.0])

    with threadpool_limits(limits=1, user_api="blas"):
        qa, ua = simulate_ramp(rr, Om, dOm, q0, t, Ba=Ba, Cs=Cs, ppf=law, rtol=1e-10, atol=1e-13)
        qb, ub = simulate_ramp(rr, Om, dOm, q0, t, Ba=Ba, Cs=Cs, ppf=law, method="magnus", substeps=4)
        qd, _ = simulate_ramp(rr, Om, dOm, q0, t, damping=lambda Omega: rr.D * 0, method="magnus")
    tip = sb.tip["w"]
    assert np.abs(qa[:, tip] - qb[:, tip]).max() < 2e-3 * np.abs(qa[:, tip]).max()
    assert np.abs(ua - ub).max() < 2e-3 * np.abs(ua).max()
    assert np.abs(qd[:, tip] - qb[:, tip]).max() > 0        # the damping override is used


def test_ppf_gap_studies_tables(cfg):
    book = {"impulse": {"open": {"z": {"reduction_50s_pct": 25.0}}}, "random_reduction_pct": 80.0}
    dm, rnd = rep.ppf_gap_tables(stage.ppf_gap_study(cfg), book, cfg["sim"]["envelope_window"])
    assert set(dm.damping_model) == {"nonspinning", "complex_rate"}
    for col in ("damping_model", "loop", "direction", "quantity", "value", "book", "rel_error"):
        assert col in dm
    z = dm[(dm.damping_model == "complex_rate") & (dm.quantity == "decay_rate_mode_1")].value.iloc[0]
    assert z == pytest.approx(0.005, rel=1e-9)
    row = dm[(dm.loop == "open") & (dm.direction == "z") & (dm.quantity == "reduction_50s_pct")]
    assert row.book.notna().all()
    assert set(rnd.bandwidth) == {"white", "band_limited"}
    assert set(rnd.measure) == {"peak", "rms", "peak_after_transient", "rms_after_transient"}
    assert np.all(np.isfinite(rnd.reduction_pct)) and np.all(rnd.book == 80.0)


def test_ramp_gap_study_table(cfg):
    sched, _ = ramp_stage.ppf_schedule_data(cfg)
    df = rep.ramp_gap_table(ramp_stage.ramp_gap_study(cfg, {k: v.value for k, v in sched.items()}))
    assert set(df.controller) == {"open", "invariable", "variable"}
    assert (df.quantity == "interp_freq_error_max_pct").sum() == 1
    assert (df.quantity == "settling_z_variable_minus_invariable_s").sum() == 1


# --- item 6: Table 3.9 and Eq 3.4's constant part -------------------------------------------
def test_table_3_9_variants_book_set(default_config):
    from flexsc.stages import spacecraft as sc_stage

    cfg = default_config["spacecraft"]
    assert sc_stage.consistent_inertia_gap(cfg) == pytest.approx(892.6, abs=1e-9)
    df = sc_stage.table_3_9_variants({"book": sc_stage.book_model_from_config(cfg)}, cfg, [0.0, 90.0], 6,
                                     book_fem={1: {"0": 0.5}})
    assert set(df.variant) == {"book", "book_Jzz_consistent", "book_Jyy_consistent"}
    z = df[df.variant == "book_Jzz_consistent"].iloc[0]
    assert z.J0_yy - z.J0_zz == pytest.approx(892.6, abs=1e-6)
    y = df[df.variant == "book_Jyy_consistent"].iloc[0]
    assert y.J0_yy - y.J0_zz == pytest.approx(892.6, abs=1e-6) and y.J0_zz == pytest.approx(5695.0)
    b = df[df.variant == "book"]
    assert np.all(b.change_vs_base_pct == 0)
    # torsion modes (J_xx only) do not move with the yy/zz choice
    tor = df[df.description.str.startswith("torsion")]
    assert np.allclose(tor.change_vs_base_pct, 0, atol=1e-9)
    row = b[(b.gamma_deg == 0.0) & (b["mode"] == 1)].iloc[0]
    assert row.book == 0.5 and row.rel_error == pytest.approx(row.value_hz / 0.5 - 1)
    assert df.book.isna().sum() == len(df) - 3          # mode 1 at 0 deg in each variant


# --- item 5: the linearised trade-off of the wing calibration --------------------------------
def test_linearised_tradeoff_small_problem():
    from flexsc.structures.wing_calibration import linearised_tradeoff

    # two residuals to keep within 0.03, one to fit; r = r0 + S dz
    r0 = np.array([0.0, 0.0, 0.2])
    S = np.array([[1.0, 0.0], [0.0, 1.0], [1.0, 1.0]])
    t, dz, _ = linearised_tradeoff(r0, S, keep=[0, 1], fit=[2], tol=0.03, dz_lo=[-1, -1], dz_hi=[1, 1])
    assert t == pytest.approx(0.14, abs=1e-9)          # 0.2 - 0.03 - 0.03
    assert np.all(np.abs(S[:2] @ dz) <= 0.03 + 1e-12)
    t2, _, _ = linearised_tradeoff(r0, S, keep=[0], fit=[2], tol=0.03, dz_lo=[-1, -1], dz_hi=[1, 1])
    assert t2 == pytest.approx(0.0, abs=1e-9)


# --- item 4: robustness variants -------------------------------------------------------------
def test_restrict_modes_and_ordering(default_config):
    import pandas as pd

    from flexsc.stages import shaping as sh_stage
    from flexsc.stages.spacecraft import book_model_from_config

    m = book_model_from_config(default_config["spacecraft"])
    m3 = sh_stage.restrict_modes(m, 3)
    assert m3.N == 3 and np.array_equal(m3.omega, m.omega[:3])
    np.testing.assert_array_equal(m3.coefficients(0.3, derivatives=False)["D"],
                                  m.coefficients(0.3, derivatives=False)["D"][:, :3])
    np.testing.assert_allclose(m3.coefficients(0.3, derivatives=False)["J"], m.coefficients(0.3, derivatives=False)["J"])
    with pytest.raises(ValueError, match="allowed"):
        sh_stage.robustness_variant(m, {}, "bogus", ["zv"], [5.0])
    df = pd.DataFrame([{"variant": "v", "shaper": s, "freq_error_pct": 5.0, "damping_ratio": 0.0,
                        "quantity": "eta1", "peak": p, "rms": p} for s, p in (("zv", 3.0), ("zvd", 2.0), ("zvdd", 1.0))])
    o = sh_stage.robustness_ordering(df)
    assert o.iloc[0].ranking == "zvdd < zvd < zv" and o.iloc[0].book_order_holds
    df.loc[df.shaper == "zvdd", "peak"] = 2.5
    o = sh_stage.robustness_ordering(df)
    assert o.iloc[0].zv_gt_zvd and not o.iloc[0].zvd_gt_zvdd and not o.iloc[0].book_order_holds
