"""Input shapers (book chapter 5): classic ZV/ZVD/ZVDD and variable-amplitude shapers."""
import numpy as np
import pytest
from scipy.integrate import solve_ivp
from scipy.spatial.transform import Rotation

from flexsc.shaping import shapers as sh

W = 2 * np.pi * 0.32


@pytest.mark.parametrize("zeta", [0.0, 0.01, 0.05])
def test_classic_shapers_cancel_their_mode(zeta):
    for order, f in enumerate((sh.zv, sh.zvd, sh.zvdd), start=1):
        s = f(W, zeta)
        assert s.amplitudes.sum() == pytest.approx(1.0) and s.amplitudes.size == order + 1
        assert sh.residual_vibration(s.amplitudes, s.times, W, zeta) < 1e-10
        assert s.duration == pytest.approx(order * np.pi / (W * np.sqrt(1 - zeta**2)))


def test_robustness_ordering_and_zero_derivative():
    eps = np.array([0.9, 0.95, 1.05, 1.1]) * W
    V = {f.__name__: sh.residual_vibration(f(W).amplitudes, f(W).times, eps) for f in (sh.zv, sh.zvd, sh.zvdd)}
    assert np.all(V["zv"] > V["zvd"]) and np.all(V["zvd"] > V["zvdd"])
    # ZVD: V is flat at the design frequency (quadratic, not linear, in the error)
    s = sh.zvd(W)
    v1, v2 = sh.residual_vibration(s.amplitudes, s.times, [1.01 * W, 1.02 * W])
    assert v2 / v1 == pytest.approx(4.0, rel=0.05)


def test_multimode_convolution_cancels_both_modes():
    w2 = 2 * np.pi * 0.88
    s = sh.convolve(sh.zv(W), sh.zvd(w2))
    assert s.amplitudes.sum() == pytest.approx(1.0) and s.amplitudes.size == 6
    for w in (W, w2):
        assert sh.residual_vibration(s.amplitudes, s.times, w) < 1e-10


def test_shaped_step_is_a_staircase_with_the_same_final_value():
    t = np.linspace(0, 10, 10001)
    u = np.ones_like(t)
    s = sh.zv(W)
    y = sh.shape_signal(t, u, s)
    assert y[0] == pytest.approx(s.amplitudes[0]) and y[-1] == pytest.approx(1.0)


def test_quaternion_propagation_norm_order_and_jacobian():
    rng = np.random.default_rng(4)
    w = np.array([0.1, -0.05, 0.2])
    q0 = np.array([1.0, 0.0, 0.0, 0.0])
    exact = Rotation.from_rotvec(w * 2.0).as_quat(scalar_first=True)   # body rate w for 2 s
    errs = []
    for n in (20, 40):
        q = sh.propagate_quaternion(np.tile(w, (n, 1)), 2.0 / n, q0)
        assert np.linalg.norm(q) == pytest.approx(1.0, abs=1e-14)
        errs.append(np.linalg.norm(q - exact))
    assert errs[1] < errs[0] / 3.5                             # second order
    rates = rng.standard_normal((7, 3)) * 0.3
    q, J = sh.propagate_quaternion(rates, 0.1, q0, jacobian=True)
    h = 1e-7
    for k, c in ((0, 0), (3, 2), (6, 1)):
        d = rates.copy()
        d[k, c] += h
        fd = (sh.propagate_quaternion(d, 0.1, q0) - q) / h
        np.testing.assert_allclose(J[k, :, c], fd, atol=1e-6)


def _problem(order, formulation, n=100):
    q = Rotation.from_euler("xyz", [60, 45, 30], degrees=True).as_quat(scalar_first=True)

    def coupling(t):                                          # Eq 3.5 with gamma = 3 deg/s * t
        g = np.deg2rad(3.0 * t)
        c, s = np.cos(g), np.sin(g)
        return np.array([[0, 0, 8.433, 0, 0, -3.4535],
                         [63.5 * c, -67.3 * s, 0, 19.26 * c, 8.99 * c, 0],
                         [63.5 * s, 67.3 * c, 0, 19.26 * s, 8.99 * s, 0]])

    return sh.VAProblem(duration=20.0, n_intervals=n, a0=sh.eigenaxis_bang_bang(q, 20.0), q_target=q,
                        coupling=coupling, omegas=2 * np.pi * np.array([0.32, 0.88, 1.79]), zetas=np.zeros(3),
                        order=order, formulation=formulation)


def _residual_modal_amplitude(p, chi, mode):
    """Integrate eta'' + omega^2 eta = -D(t)^T a(t) (Eq 5.15) through the slew, interval by
    interval; return the free-vibration amplitude left after it."""
    omega = p.omegas[mode]
    a = chi * p.a0[:, None]
    x = np.zeros(2)
    for k in range(p.n_intervals):
        def f(t, y, ak=a[:, k]):
            return [y[1], -omega**2 * y[0] - p.coupling(t)[:, mode] @ ak]
        x = solve_ivp(f, (k * p.dt, (k + 1) * p.dt), x, rtol=1e-11, atol=1e-13).y[:, -1]
    return np.hypot(x[0], x[1] / omega)


@pytest.mark.parametrize("order", [1, 2, 3])
@pytest.mark.parametrize("formulation", ["exact", "book"])
def test_va_shaper_meets_its_constraints(order, formulation):
    p = _problem(order, formulation)
    r = sh.solve_va_shaper(p)
    assert r.success, r.message
    assert r.residuals["vibration"] < 1e-10 and r.residuals["final_rate"] < 1e-12 and r.residuals["attitude"] < 1e-9
    if formulation == "book":
        assert r.intervals_per_period.tolist() == [16, 6, 3] and np.all(np.abs(r.period_rounding) < 0.08)


def test_va_zv_suppresses_the_designed_modes_unlike_bang_bang():
    p = _problem(1, "exact", n=50)
    r = sh.solve_va_shaper(p)
    bang = np.tile(np.r_[np.ones(25), -np.ones(25)], (3, 1))
    for mode in range(3):
        shaped = _residual_modal_amplitude(p, r.chi, mode)
        unshaped = _residual_modal_amplitude(p, bang, mode)
        assert shaped < 1e-6 * unshaped and unshaped > 1e-4


@pytest.mark.parametrize("order", [1, 2])
def test_va_shaper_about_one_body_axis_equals_the_eigen_axis_posing(order):
    """A slew about the body x axis alone (a0 = (a, 0, 0): no decision variables on y, z and the
    attitude's y, z components identically zero) gives the staircase of the same slew posed about
    the eigen-axis (1, 1, 1)/sqrt 3 with equal coupling rows (the 7.3 twin's posing): there the
    modal force is -sqrt 3 |a0| chi, so a single-axis row sqrt 3 times as large is the same plant."""
    from flexsc.spacecraft.kinematics import axis_angle_to_quat
    angle, n, modes = np.radians(60.0), 40, 2 * np.pi * np.array([0.5, 1.4])
    ones = np.ones((3, modes.size))

    def solve(axis, coupling):
        q = axis_angle_to_quat(axis, angle)
        return sh.solve_va_shaper(sh.VAProblem(duration=20.0, n_intervals=n, a0=sh.eigenaxis_bang_bang(q, 20.0),
                                               q_target=q, coupling=lambda t: coupling, omegas=modes,
                                               zetas=np.full(2, 0.01), order=order), tol=1e-12, maxiter=300)
    eigen = solve(np.ones(3) / np.sqrt(3.0), ones)
    single = solve(np.array([1.0, 0.0, 0.0]), np.sqrt(3.0) * ones * np.array([[1.0], [0.0], [0.0]]))
    assert single.success and eigen.success
    assert max(single.residuals[k] for k in ("vibration", "final_rate", "attitude")) < 1e-9
    assert np.all(single.torque_accel[1:] == 0.0) and np.all(single.chi[1:] == 0.0)
    # the eigen-axis objective sums three equal rows; SQP stops at ftol 1e-12, so the optimum agrees
    # to ~1e-11 in the objective and to its square root in chi
    assert 3 * single.objective == pytest.approx(eigen.objective, rel=1e-9)
    assert single.chi[0] == pytest.approx(eigen.chi.mean(axis=0), abs=1e-4)
    assert np.abs(single.chi[0]).max() > 1.0 + 1e-3          # shaped: not the bang-bang's +-1


def test_shaping_figures_of_a_slew_that_leaves_eta1_unexcited(tmp_path):
    """A slew about an axis that does not couple to mode 1 (every residual peak of eta1 exactly 0)
    still gets its sensitivity map and trade-off figure, on a linear scale, saying so."""
    import matplotlib.pyplot as plt
    import pandas as pd

    from flexsc.reports import shaping as rep
    grid = [(s, e, z) for s in ("unshaped", "zv") for e in (-5.0, 0.0, 5.0) for z in (0.0, 0.01)]
    sweep = pd.DataFrame([{"shaper": s, "freq_error_pct": e, "damping_ratio": z, "quantity": q, "peak": p}
                          for s, e, z in grid for q, p in (("eta1", 0.0), ("eta3", 1e-3 * (1 + abs(e))))])
    rep.plot_sensitivity_maps(sweep, tmp_path / "map.png")
    rep.plot_sensitivity_maps(sweep, tmp_path / "map3.png", quantity="eta3")
    trade = pd.DataFrame([{"shaper": s, "duration_s": d, "eta1_peak": 0.0, "peak_torque_Nm": 1.0 / d}
                          for s in ("unshaped", "zv") for d in (10.0, 20.0)])
    rep.plot_tradeoff(trade, tmp_path / "trade.png")
    for name in ("map.png", "map3.png", "trade.png"):
        assert plt.imread(tmp_path / name).shape[0] > 100

# ------------------------------------------------ the design follows the plant (configs not the book's)
def test_design_damping_follows_the_plant_unless_set(default_config):
    import copy
    from dataclasses import replace

    from flexsc.stages.shaping import design_damping, design_from_config
    from flexsc.stages.spacecraft import book_model_from_config

    design = design_from_config(copy.deepcopy(default_config["shaping"]))
    assert design.zeta is None                       # default: the plant's damping
    model = book_model_from_config(default_config["spacecraft"])
    assert design_damping(model, design) == 0.0
    damped = replace(model, zeta=np.full(model.N, 0.01))     # spacecraft.damping_ratio: 0.01
    assert design_damping(damped, design) == 0.01
    assert design_damping(damped, replace(design, zeta=0.0)) == 0.0   # a key that says otherwise


def test_restrict_modes_of_the_two_wing_fe_model_keeps_each_wings_shaped_modes(default_config):
    """The fe set's coordinates are wing 1's modes then wing 2's (same frequencies): the
    restricted plant keeps the first n modes of each wing and both wings' rigid bodies."""
    from flexsc import spacecraft as sc
    from flexsc.stages.shaping import restrict_modes
    from flexsc.stages.spacecraft import fe_model_from_config
    from spacecraft_fixtures import _DictArt, synthetic_wing

    w = synthetic_wing(np.random.default_rng(7), nx=5, ny=3)
    blocks, omega, desc = sc.wing_from_artefact(_DictArt(w), 5)
    fe = fe_model_from_config(default_config["spacecraft"], blocks, omega, desc)
    r = restrict_modes(fe, 3)
    assert [p.n for p in r.parts] == [3, 3] and r.N == 6
    np.testing.assert_array_equal(r.omega, np.concatenate([fe.omega[:3], fe.omega[5:8]]))
    np.testing.assert_array_equal(r.J_fixed, fe.J_fixed)
    c0, c1 = fe.coefficients(0.3, derivatives=False), r.coefficients(0.3, derivatives=False)
    np.testing.assert_allclose(c1["J"], c0["J"], rtol=1e-12)        # the rigid inertia is kept
    np.testing.assert_array_equal(c1["D"], c0["D"][:, [0, 1, 2, 5, 6, 7]])


def test_nominal_slews_run_on_the_plants_damping(default_config):
    """The nominal slews (Figs 5.13-5.18, 5.23-5.25) and the frequency-error cases run on the
    plant of spacecraft.damping_ratio, not on an undamped one; the robustness list's dampings stay."""
    from dataclasses import replace

    from flexsc.io.config import ConfigError
    from flexsc.stages.shaping import nominal_damping, plant_cases
    from flexsc.stages.spacecraft import book_model_from_config

    model = book_model_from_config(default_config["spacecraft"])
    rob = {"freq_error_pct": [0.0, 5.0], "damping": [0.0, 0.01]}
    assert plant_cases(model, rob) == [(0.0, 0.0), (0.0, 0.01), (5.0, 0.0), (5.0, 0.01)]
    damped = replace(model, zeta=np.full(model.N, 0.02))
    assert nominal_damping(damped) == 0.02
    assert (0.0, 0.02) in plant_cases(damped, rob) and (5.0, 0.02) in plant_cases(damped, rob)
    with pytest.raises(ConfigError, match="spacecraft.damping_ratio"):
        nominal_damping(replace(model, zeta=np.linspace(0.0, 0.01, model.N)))
