"""The compiled spacecraft backend (flexsc.spacecraft.fast, ``backend="fast"``): its right-hand
side equals the reference one at random states, its DOP853 takes the steps of scipy's, the
first-order model still conserves the inertial angular momentum to solver precision, the
slews and the nominal torque table equal the reference to the integration tolerance, and a
failing integration raises."""
from pathlib import Path

import numpy as np
import pytest
import yaml

from flexsc import spacecraft as sc  # noqa: E402
from flexsc.shaping import slew  # noqa: E402
from flexsc.stages.shaping import maneuver_from_config  # noqa: E402
from flexsc.stages.spacecraft import book_model_from_config, fe_model_from_config  # noqa: E402
from flexsc.spacecraft.dynamics import integrate_compiled  # noqa: E402
from spacecraft_fixtures import synthetic_wing  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
CONFIG = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())
CFG = CONFIG["spacecraft"]


@pytest.fixture(scope="module")
def book():
    return book_model_from_config(CFG)


@pytest.fixture(scope="module")
def fe():
    """Two synthetic point-mass wings (every coupling block non-zero: B, G, K_W, f_c, g10),
    damped."""
    from spacecraft_fixtures import _DictArt
    w = synthetic_wing(np.random.default_rng(7), nx=4, ny=3)
    blocks, omega, desc = sc.wing_from_artefact(_DictArt(w), 4)
    m = fe_model_from_config(CFG, blocks, omega, desc)
    return sc.SpacecraftModel(J_fixed=m.J_fixed, parts=m.parts, omega=m.omega, mode_types=m.mode_types,
                              labels=m.labels, zeta=0.02)


def _gam(t):
    """A non-uniform wing motion (gamma'' terms active)."""
    return 0.3 * np.sin(1.1 * t) + 0.1 * t, 0.33 * np.cos(1.1 * t) + 0.1, -0.363 * np.sin(1.1 * t)


@pytest.mark.parametrize("which", ["book", "fe"])
@pytest.mark.parametrize("order", [0, 1])
def test_rhs_equals_reference_at_random_states(which, order, book, fe):
    model = {"book": book, "fe": fe}[which]
    rng = np.random.default_rng(11)
    tau = lambda t, x: np.array([1.0, -2.0, 0.5]) * (1 + np.sin(t)) + 0.1 * x[4:7]  # noqa: E731
    for torque in (None, tau):
        ref = sc.rhs_factory(model, _gam, order=order, torque=torque)
        new = sc.rhs_factory(model, _gam, order=order, torque=torque, backend="fast")
        defs = sc.rhs_factory(model, _gam, order=order, torque=torque, fast=False)
        for _ in range(20):
            x = rng.standard_normal(7 + 2 * model.N) * np.r_[np.ones(4), 0.1 * np.ones(3), np.ones(2 * model.N)]
            t = rng.uniform(0, 40)
            a, b, c = ref(t, x), new(t, x), defs(t, x)
            assert np.abs(a - b).max() <= 1e-12 * np.abs(a).max()
            assert np.abs(c - b).max() <= 1e-11 * np.abs(c).max()


def test_reference_is_the_default():
    """The workflow's artefacts stay those of the reference backend until the config selects
    the compiled one."""
    import inspect
    for fn in (sc.rhs_factory, sc.simulate, slew.simulate_slew, slew.flexible_torque_table):
        assert inspect.signature(fn).parameters["backend"].default == "reference", fn.__name__


def test_unknown_backend_rejected(book):
    with pytest.raises(ValueError, match="backend"):
        sc.rhs_factory(book, 0.0, order=1, backend="numba")
    with pytest.raises(ValueError, match="backend"):
        sc.simulate(book, rate=0.1, duration=1.0, order=1, eta0=np.zeros(book.N), backend="gpu")
    man = slew.Maneuver(duration=4.0, n_intervals=4, q_target=np.array([1.0, 0, 0, 0]), gamma0=0.0, wing_rate=0.0)
    with pytest.raises(ValueError, match="backend"):
        slew.flexible_torque_table(book, slew.bang_bang_chi(4), man, 1e-8, 1e-10, backend="numba")
    with pytest.raises(ValueError, match="backend"):
        slew.simulate_slew(book, lambda t: np.zeros(3), man, 1.0, 1e-8, 1e-10, 0.1, backend="numba")


@pytest.mark.parametrize("order", [0, 1])
def test_simulate_same_steps_as_solve_ivp(order, book):
    eta0 = sc.static_tip_initial(book, 0.1)
    kw = dict(rate=np.radians(20.0), duration=4.0, order=order, eta0=eta0, w0=(0.01, -0.02, 0.003),
              output_step=0.05, rtol=1e-10, atol=1e-12)
    r = sc.simulate(book, **kw)
    f = sc.simulate(book, backend="fast", **kw)
    assert f.nfev == r.nfev                           # scipy's step-size sequence, step for step
    np.testing.assert_array_equal(f.t, r.t)
    scale = np.abs(r.X).max(axis=0) + 1e-12
    assert (np.abs(f.X - r.X) / scale).max() < 1e-10
    assert np.abs(f.H_inertial - r.H_inertial).max() < 1e-9 * np.abs(r.H_inertial).max()
    np.testing.assert_allclose(f.euler, r.euler, atol=1e-10)
    np.testing.assert_allclose(f.tip, r.tip, atol=1e-12)


def test_momentum_conserved_first_order(fe):
    """First-order model (Lagrangian): R(q) H constant to solver precision on the fe model with
    every coupling block; the zero-order model drifts orders of magnitude more."""
    eta0 = sc.static_tip_initial(fe, 0.1)
    drift = {}
    for order in (1, 0):
        r = sc.simulate(fe, rate=np.radians(20.0), duration=5.0, order=order, eta0=eta0, w0=(0.01, -0.02, 0.005),
                        output_step=0.05, rtol=1e-11, atol=1e-13, backend="fast")
        H = r.H_inertial
        drift[order] = np.linalg.norm(H - H[0], axis=1).max() / np.linalg.norm(H[0])
    assert drift[1] < 1e-9
    assert drift[0] > 1e3 * drift[1]


def test_fast_rhs_conserves_momentum_with_accelerating_wings(fe):
    """gamma'' terms: the compiled right-hand side under solve_ivp, as the reference test."""
    from scipy.integrate import solve_ivp
    f = sc.rhs_factory(fe, _gam, order=1, backend="fast")
    x0 = np.concatenate([[1, 0, 0, 0], [0.01, -0.02, 0.005], sc.static_tip_initial(fe, 0.1), np.zeros(fe.N)])
    sol = solve_ivp(f, (0, 3.0), x0, method="DOP853", rtol=1e-10, atol=1e-12, t_eval=np.linspace(0, 3, 31))
    H = sc.momentum_inertial(fe, sol.t, sol.y.T, _gam)
    assert np.linalg.norm(H - H[0], axis=1).max() < 1e-8 * np.linalg.norm(H[0])


def test_prescribed_mode_gives_the_acceleration(fe):
    """Torque mode 'prescribed': the platform follows the tabulated acceleration exactly."""
    a = np.array([[0.01, -0.02, 0.03], [-0.01, 0.0, 0.02]])
    x0 = np.concatenate([[1, 0, 0, 0], np.zeros(3), sc.static_tip_initial(fe, 0.05), np.zeros(fe.N)])
    t = np.array([0.5, 1.0, 1.5, 2.0])
    X, _, _ = integrate_compiled(fe, order=1, gamma0=0.2, rate=0.1, x0=x0, edges=[0.0, 1.0, 2.0], t_out=t,
                                 rtol=1e-11, atol=1e-13, torque="prescribed", table=a, interval=1.0)
    w_expected = np.array([0.5 * a[0], a[0], a[0] + 0.5 * a[1], a[0] + a[1]])
    np.testing.assert_allclose(X[:, 4:7], w_expected, atol=1e-11)


def test_failed_integration_raises(book):
    x0 = np.r_[1.0, 0, 0, 0, np.nan, 0, 0, np.zeros(2 * book.N)]
    with pytest.raises(RuntimeError, match="DOP853 failed"):
        integrate_compiled(book, order=1, gamma0=0.0, rate=0.1, x0=x0, edges=[0.0, 1.0], t_out=[0.5],
                           rtol=1e-8, atol=1e-10)


@pytest.fixture(scope="module")
def short_slew(book):
    sh = CONFIG["shaping"]
    cfg = {**sh, "maneuver": {**sh["maneuver"], "duration": 4.0, "settle": 1.0},
           "design": {**sh["design"], "n_intervals": 8}}
    return maneuver_from_config(cfg), cfg


def test_slew_and_torque_table_equal_reference(book, short_slew):
    man, cfg = short_slew
    chi = slew.bang_bang_chi(man.n_intervals)
    rtol, atol = 1e-8, 1e-10
    ref = slew.flexible_torque_table(book, chi, man, rtol, atol)
    new = slew.flexible_torque_table(book, chi, man, rtol, atol, backend="fast")
    assert np.abs(new - ref).max() < 1e-9 * np.abs(ref).max()
    tau = slew.chebyshev_torque(ref, man)
    plant = slew.plant(book, 0.1, 0.01)
    r = slew.simulate_slew(plant, tau, man, 1.0, rtol, atol, 0.05)
    f = slew.simulate_slew(plant, tau, man, 1.0, rtol, atol, 0.05, backend="fast")
    assert f["nfev"] == r["nfev"]
    for k in ("q", "omega", "eta", "eta_dot", "tip"):
        assert np.abs(f[k] - r[k]).max() <= 1e-7 * (np.abs(r[k]).max() + 1e-12), k
    np.testing.assert_array_equal(f["torque"], r["torque"])
    np.testing.assert_allclose(f["attitude_error_deg"], r["attitude_error_deg"], atol=1e-9)
    # a torque function without a Chebyshev table: solve_ivp with the compiled right-hand side
    rig = slew.rigid_torque_law(book, chi, man)
    r2 = slew.simulate_slew(book, rig, man, 1.0, rtol, atol, 0.05)
    f2 = slew.simulate_slew(book, rig, man, 1.0, rtol, atol, 0.05, backend="fast")
    assert np.abs(f2["eta"] - r2["eta"]).max() <= 1e-7 * np.abs(r2["eta"]).max()


def test_system_rule_check_of_the_compiled_backend(fe, monkeypatch):
    """stages.spacecraft.compiled_backend_check (run by the system rules, which also compiles the
    kernels before the simulations): rounding-level agreement on a coupled model, and a failure
    when the compiled coefficients are wrong (here: the fitted harmonics of one model given to
    another)."""
    from flexsc.core.errors import NumericalFailure
    from flexsc.stages.spacecraft import compiled_backend_check

    got = compiled_backend_check(fe)
    assert set(got) == {"fast", "compiled_dop853", "prescribed_torque"}
    assert max(got.values()) < 1e-9, got
    stiffer = sc.SpacecraftModel(J_fixed=fe.J_fixed, parts=fe.parts, omega=1.5 * fe.omega,
                                 mode_types=fe.mode_types, labels=fe.labels, zeta=fe.zeta)
    monkeypatch.setattr(fe, "fast_arrays", stiffer.fast_arrays)
    with pytest.raises(NumericalFailure, match="compiled backend differs"):
        compiled_backend_check(fe)


@pytest.mark.parametrize("adaptive", [False, True])
def test_compiled_smc_loop_is_as_accurate_as_the_reference(fe, adaptive):
    """6.3.2.2 on the compiled loop (plant, three-axis law 6.53 and DOP853; flexsc.control.
    spacecraft_smc_loop) against solve_ivp on the Python plant and law, wings turning, with a
    torque limit and optionally the adapted gains: against the same run at rtol 1e-11 every
    history's error is at most 10x the reference's (both integrate to the same tolerance)."""
    import math

    from flexsc.control import attitude_smc as A
    from flexsc.spacecraft import kinematics as kin
    g = A.SmcGains(lam=0.1, k=5.0, phi=0.002, torque_limit=6.0, adaptive=adaptive, gamma_k=50.0, k_max=8.0)
    J_nom = fe.coefficients(math.radians(45.0), derivatives=False)["J"]
    q_d = kin.euler321_to_quat(*np.radians([20.0, 10.0, -15.0]))

    def run(backend, rtol=1e-6, atol=1e-9):
        return A.simulate_spacecraft(fe, g, J_nom=J_nom, q0=np.array([1.0, 0, 0, 0]), w0=np.radians([0.05, -0.2, 0.05]),
                                     q_d=q_d, wing_rate=math.radians(2.0), duration=20.0, rtol=rtol, atol=atol,
                                     backend=backend).data

    ref, fast, tight = run("reference"), run("fast"), run("reference", rtol=1e-11, atol=1e-14)
    assert np.abs(ref["tau"]).max() == pytest.approx(6.0)            # the torque limit acts
    if adaptive:
        assert ref["k_hat"][-1].max() > g.k
    for k, v in tight.items():
        peak = np.abs(v).max()
        if peak == 0:
            assert np.abs(fast[k]).max() == 0, k
            continue
        e_ref, e_fast = np.abs(ref[k] - v).max() / peak, np.abs(fast[k] - v).max() / peak
        assert e_fast <= 10 * e_ref + 1e-9, (k, e_fast, e_ref)


def test_compiled_smc_loop_runs_the_difference_error_only(fe):
    from flexsc.control import attitude_smc as A
    g = A.SmcGains(lam=0.1, k=5.0, phi=0.002, error="composition")
    with pytest.raises(ValueError, match="difference"):
        A.simulate_spacecraft(fe, g, J_nom=np.eye(3) * 1e3, q0=np.array([1.0, 0, 0, 0]), w0=np.zeros(3),
                              q_d=np.array([1.0, 0, 0, 0]), duration=1.0, backend="fast")
