"""Time-varying spin (book 4.3.2.3): the fixed reduced real basis against the full FE model."""
import copy

import numpy as np
import pytest
import yaml
from threadpoolctl import threadpool_limits

from flexsc.io.config import smart_beam_section
from flexsc.stages.smart_beam import smart_beam
from flexsc.structures.spin_ramp import project, ramp, simulate_full_fe, simulate_ramp, static_tip_shape


@pytest.fixture(scope="module")
def sb(root):
    c = copy.deepcopy(smart_beam_section(yaml.safe_load(open(root / "config" / "config.yaml"))))
    c["n_elements"] = 8
    return smart_beam(c)


def test_reduced_basis_matches_full_fe_on_a_ramp(sb):
    q0 = static_tip_shape(sb.mats, sb.tip["w"], 0.02)
    Om, dOm = ramp(np.pi, 5.0)
    t = np.linspace(0.0, 5.0, 251)
    with threadpool_limits(limits=1, user_api="blas"):
        qf = simulate_full_fe(sb.mats, Om, dOm, q0, t, substeps=2)
        errs = {}
        for n_r in (8, 20):
            q, _ = simulate_ramp(project(sb.mats, n_r), Om, dOm, q0, t, rtol=1e-9, atol=1e-13)
            errs[n_r] = [np.abs(q[:, sb.tip[d]] - qf[:, sb.tip[d]]).max() / np.abs(qf[:, sb.tip[d]]).max()
                         for d in ("v", "w", "theta_x")]
    assert max(errs[20]) < 3e-3
    assert all(a > b for a, b in zip(errs[8], errs[20]))
    # the spin ramp couples the initial z deflection into y (Coriolis and Euler terms)
    assert np.abs(qf[:, sb.tip["v"]]).max() > 1e-3 * 0.02


def test_euler_term_matters(sb):
    """Dropping the Omega'/2 G1 term changes the response: it is not negligible."""
    q0 = static_tip_shape(sb.mats, sb.tip["w"], 0.02)
    Om, dOm = ramp(np.pi, 2.0)
    t = np.linspace(0.0, 3.0, 151)
    rr = project(sb.mats, 8)
    with threadpool_limits(limits=1, user_api="blas"):
        a, _ = simulate_ramp(rr, Om, dOm, q0, t)
        b, _ = simulate_ramp(rr, Om, lambda s: 0.0, q0, t)
    k = sb.tip["v"]
    assert np.abs(a[:, k] - b[:, k]).max() > 1e-3 * np.abs(a[:, k]).max()


def test_interp_rows_equals_numpy_interp_bit_for_bit():
    """The schedule interpolation of the spin-ramp right-hand side (one call for all columns)
    equals np.interp column by column, at and between the grid points and beyond both ends."""
    import numpy as np

    from flexsc.structures.spin_ramp import interp_rows

    r = np.random.default_rng(5)
    xp = np.sort(r.uniform(0.0, 3.2, 7))
    fp = r.standard_normal((7, 5))
    xs = np.concatenate([xp, r.uniform(-0.5, 3.7, 2000)])
    for x in xs:
        ref = np.array([np.interp(x, xp, fp[:, j]) for j in range(fp.shape[1])])
        assert np.array_equal(interp_rows(x, xp, fp), ref), x


# --- the compiled backend (flexsc.structures.spin_ramp_fast) ------------------------------------
@pytest.fixture(scope="module")
def tabled(sb):
    """A 6-mode basis with a spin-dependent damping table (3 knots), a 2-filter scheduled PPF law
    (3 knots) and random actuator/sensor influence: every term of the right-hand side active."""
    from flexsc.structures.smart_beam import modal_damping
    from flexsc.structures.spin_ramp import DampingSchedule, PPFSchedule

    rr = project(sb.mats, 6, modal_damping(sb.mats, 0.005))
    r = np.random.default_rng(4)
    grid = np.array([0.0, 1.5, np.pi])
    X = r.standard_normal((3, 6, 6)) * 0.05
    Ds = np.array([rr.D + x @ x.T for x in X])                      # symmetric, positive
    damping = DampingSchedule(grid, Ds)
    W = np.array([[1.2, 12.0], [1.0, 11.5], [0.8, 11.0]])
    G = np.array([[20.0, 40.0], [25.0, 35.0], [30.0, 30.0]])
    law = PPFSchedule(grid, W, G, 0.4)
    Ba = r.standard_normal((6, 2)) * 1e-3
    Cs = r.standard_normal((2, 6)) * 10
    q0 = static_tip_shape(sb.mats, sb.tip["w"], 0.02)
    return rr, damping, law, Ba, Cs, q0


def test_schedules_equal_the_previous_laws_bit_for_bit(tabled):
    """PPFSchedule and DampingSchedule evaluate exactly the formulas of the former closures of the
    stage (interp_rows of the filter frequencies and gains; the clipped linear blend of D)."""
    from bisect import bisect_left

    from flexsc.structures.spin_ramp import PPFSchedule, interp_rows

    rr, damping, law, Ba, Cs, q0 = tabled
    knots = law.Omega.tolist()
    fixed = PPFSchedule.invariable(law.W, law.G, law.zeta_c)
    for Om in np.concatenate([law.Omega, np.random.default_rng(0).uniform(-0.5, 3.7, 300)]):
        w, g = interp_rows(Om, knots, law.W), interp_rows(Om, knots, law.G)
        for a, b in zip(law(Om), (w**2, 2 * law.zeta_c * w, g)):
            assert np.array_equal(a, b)
        for a, b in zip(fixed(Om), (law.W[0] ** 2, 2 * law.zeta_c * law.W[0], law.G[0])):
            assert np.array_equal(a, b)
        j = min(max(bisect_left(knots, Om) - 1, 0), len(knots) - 2)
        a = min(max((Om - knots[j]) / (knots[j + 1] - knots[j]), 0.0), 1.0)
        assert np.array_equal(damping(Om), (1 - a) * damping.Ds[j] + a * damping.Ds[j + 1])
    assert np.array_equal(law.gains([0.3, 2.0, 9.0]), np.array([law(x)[2] for x in (0.3, 2.0, 9.0)]))


@pytest.mark.parametrize("t", [0.0, 0.37, 1.0, 1.9999, 2.0, 2.5])
def test_compiled_rhs_equals_the_first_order_matrix(tabled, t):
    """The compiled right-hand side is A(t) y with A of the reference (_first_order_matrix), before,
    at and after the end of the ramp and at and between the table knots (Omega(1 s) = pi / 2)."""
    from flexsc.structures import spin_ramp as srm
    from flexsc.structures import spin_ramp_fast as fast

    rr, damping, law, Ba, Cs, q0 = tabled
    Om, dOm = ramp(np.pi, 2.0)
    args = srm._fast_args(rr, Om, Ba, Cs, law, 2, damping)
    y = np.random.default_rng(int(100 * t)).standard_normal(16) * np.r_[np.ones(12), 100 * np.ones(4)]
    out = np.empty(16)
    n, nf = 6, 2
    work = (np.empty((n, n)), np.empty((n, n)), np.empty(nf), np.empty(nf), np.empty(nf), np.empty(n))
    fast._rhs(t, y, out, *args, *work)
    ref = srm._first_order_matrix(rr, Om(t), dOm(t), Ba, Cs, law, nf, damping(Om(t))) @ y
    np.testing.assert_allclose(out, ref, rtol=0, atol=1e-13 * np.abs(ref).max())


def test_compiled_rk45_takes_the_steps_of_solve_ivp(tabled):
    """backend 'fast' (compiled RK45) against solve_ivp's RK45 on the Python right-hand side: the
    same number of evaluations to rounding (same initial step, step control) and the same trajectory
    to rounding, far below the tolerance; voltages too."""
    from scipy.integrate import solve_ivp

    from flexsc.structures import spin_ramp as srm
    from flexsc.structures import spin_ramp_fast as fast

    rr, damping, law, Ba, Cs, q0 = tabled
    Om, dOm = ramp(np.pi, 2.0)
    t = np.arange(151) * 0.02
    kw = dict(Ba=Ba, Cs=Cs, ppf=law, damping=damping, rtol=1e-9, atol=1e-13)
    with threadpool_limits(limits=1, user_api="blas"):
        qa, ua = simulate_ramp(rr, Om, dOm, q0, t, backend="reference", **kw)
        qb, ub = simulate_ramp(rr, Om, dOm, q0, t, backend="fast", **kw)
        qc, uc = simulate_ramp(rr, Om, dOm, q0, t, **kw)                      # auto: the fast one
    assert np.array_equal(qb, qc) and np.array_equal(ub, uc)
    assert np.abs(qa - qb).max() < 1e-9 * np.abs(qa).max()
    assert np.abs(ua - ub).max() < 1e-9 * np.abs(ua).max()
    # evaluation count: scipy's RK45 on the same system (the reference path's own right-hand side)
    y0 = np.concatenate([np.linalg.lstsq(rr.Phi0, q0, rcond=None)[0], np.zeros(6 + 4)])
    args = srm._fast_args(rr, Om, Ba, Cs, law, 2, damping)
    _, nfev, status = fast.rk45(t, y0, 1e-9, 1e-13, *args)

    def rhs(s, y):
        return srm._first_order_matrix(rr, Om(s), dOm(s), Ba, Cs, law, 2, damping(Om(s))) @ y
    sol = solve_ivp(rhs, (t[0], t[-1]), y0, t_eval=t, rtol=1e-9, atol=1e-13)
    # the same step control takes the same steps up to rounding: a step whose error norm lies within
    # rounding of 1 can be accepted by one and rejected by the other (the reference evaluates the
    # right-hand side by a BLAS product, the compiled one by loops; pow differs by an ulp between
    # LLVM and CPython), which costs a few evaluations in ~10^4 (seen: 9206 against 9200)
    assert status == 0 and abs(nfev - sol.nfev) <= 2e-3 * sol.nfev, (nfev, sol.nfev)


def test_compiled_magnus_equals_the_expm_midpoint_rule(tabled):
    """The compiled exponential midpoint rule (Taylor action of the balanced exponential, stored
    exp(h A) after the ramp) equals the reference (scipy expm per substep) to rounding."""
    from flexsc.structures import spin_ramp as srm
    from flexsc.structures import spin_ramp_fast as fast

    rr, damping, law, Ba, Cs, q0 = tabled
    Om, dOm = ramp(np.pi, 1.5)
    t = np.arange(151) * 0.02                    # 1.5 s of ramp, then 1.5 s at constant speed
    kw = dict(Ba=Ba, Cs=Cs, ppf=law, damping=damping, method="magnus", substeps=2)
    with threadpool_limits(limits=1, user_api="blas"):
        qa, ua = simulate_ramp(rr, Om, dOm, q0, t, backend="reference", **kw)
        qb, ub = simulate_ramp(rr, Om, dOm, q0, t, backend="fast", **kw)
        qo, _ = simulate_ramp(rr, Om, dOm, q0, t, method="magnus", backend="reference")
        qp, _ = simulate_ramp(rr, Om, dOm, q0, t, method="magnus", backend="fast")
    assert np.abs(qa - qb).max() < 1e-11 * np.abs(qa).max()
    assert np.abs(ua - ub).max() < 1e-11 * np.abs(ua).max()
    assert np.abs(qo - qp).max() < 1e-11 * np.abs(qo).max()                 # open loop, fixed rr.D
    # both code paths of the kernel ran: series during the ramp, stored exponentials after it
    y0 = np.concatenate([np.linalg.lstsq(rr.Phi0, q0, rcond=None)[0], np.zeros(6 + 4)])
    bal = srm._balancing(rr, Om, Ba, Cs, law, 2, damping, t[-1])
    _, n_series, n_matrix = fast.magnus(t, y0, 2, bal, *srm._fast_args(rr, Om, Ba, Cs, law, 2, damping))
    assert n_series >= 150 and n_matrix >= 100 and n_series + n_matrix == 300


def test_compiled_backend_needs_tables_and_fails_loudly(tabled):
    from flexsc.core.errors import NumericalFailure

    rr, damping, law, Ba, Cs, q0 = tabled
    Om, dOm = ramp(np.pi, 2.0)
    t = np.arange(51) * 0.02
    with pytest.raises(ValueError, match="backend 'fast' needs"):
        simulate_ramp(rr, Om, dOm, q0, t, Ba=Ba, Cs=Cs, ppf=lambda Omega: law(Omega), backend="fast")
    with pytest.raises(ValueError, match="backend 'fast' needs"):
        simulate_ramp(rr, Om, lambda s: 0.0, q0, t, backend="fast")
    bad = Ba.copy()
    bad[0, 0] = np.nan                           # NaN error norm: the step shrinks until too small
    for method in ("RK45", "magnus"):
        with pytest.raises(NumericalFailure, match="compiled"):
            simulate_ramp(rr, Om, dOm, q0, t, Ba=bad, Cs=Cs, ppf=law, damping=damping, method=method,
                          backend="fast")


def test_schedule_rule_check_of_the_compiled_ramp_backend(root, monkeypatch):
    """stages.smart_beam_ramp.ramp_backend_check (rule control_ppf_schedule; it also compiles both
    kernels before the ramp jobs): rounding-level agreement of both integrators on the book's
    ramp with a scheduled law, and a failure when the compiled kernel is fed a wrong table."""
    from flexsc.core.errors import NumericalFailure
    from flexsc.stages import smart_beam_ramp as stage
    c = copy.deepcopy(smart_beam_section(yaml.safe_load(open(root / "config" / "config.yaml"))))
    grid = np.asarray(c["ramp"]["schedule_Omega"], dtype=float)
    nf = c["ppf"]["n_filters"]
    sched = {"Omega": grid, "frequency": np.outer(1 + 0.05 * grid, 40.0 * np.arange(1, nf + 1) ** 2),   # rad/s
             "G": np.full((grid.size, nf), 50.0)}
    got = stage.ramp_backend_check(c, sched, t_check=0.2)
    assert set(got) == {"RK45", "magnus"} and max(got.values()) < 1e-9, got
    from flexsc.structures import spin_ramp_fast

    real_rk45 = spin_ramp_fast.rk45

    def off_by_one_percent(*args):                    # a kernel whose trajectory is 1 % off
        Y, *rest = real_rk45(*args)
        return (1.01 * Y, *rest)

    monkeypatch.setattr(spin_ramp_fast, "rk45", off_by_one_percent)
    with pytest.raises(NumericalFailure, match="RK45"):
        stage.ramp_backend_check(c, sched, t_check=0.2)
