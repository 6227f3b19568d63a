"""Modal PPF coupling control (flexsc.control.coupling_ppf, book Eq 6.59-6.67)."""
import math

import numpy as np
import pytest

from flexsc.control import coupling_ppf as cp
from test_piezo_plate import synthetic_plant


@pytest.fixture(scope="module")
def plant():
    return synthetic_plant()


@pytest.mark.parametrize("kappa, stable", [(0.5, True), (0.95, True), (1.05, False), (1.5, False)])
def test_condition_6_62_agrees_with_the_eigenvalues(plant, kappa, stable):
    """Collocated gauge/patches: the static condition 6.62 (with the gain G Omega_c^2 1) holds
    exactly when every closed-loop eigenvalue of 6.61 (hub clamped) and of 6.65 (hub free, the
    attitude law linearised in the boundary layer) has a negative real part."""
    # exactly collocated sensor: B_s proportional to B_a
    ppf = cp.design_ppf(plant, zeta_c=0.4, kappa=kappa, B_s=plant.B_a[:, 0] * 30.0)
    margin = cp.stability_margin_662(plant, ppf)
    clamped = cp.clamped_closed_loop(plant, ppf).real.max()
    coupled = cp.coupled_closed_loop(plant, ppf, lam=0.2, k=0.1, phi=0.002, J_nom=plant.J_total).real.max()
    assert (margin > 0) == stable
    assert (clamped < 0) == stable
    assert (coupled < 0) == stable
    assert margin == pytest.approx(1 - kappa, abs=1e-9)


def test_gain_rule_with_the_root_gauge(plant):
    """With the real (nearly collocated) root gauge the rule keeps its meaning: kappa 0.5 stable."""
    ppf = cp.design_ppf(plant, zeta_c=0.4, kappa=0.5)
    assert ppf.G.shape == (1, 4) and np.all(ppf.G > 0)
    assert cp.stability_margin_662(plant, ppf) > 0
    assert cp.clamped_closed_loop(plant, ppf).real.max() < 0


def test_law_is_the_attitude_smc_code(plant):
    """6.67 = 6.53 on one axis: tau = -lam J cos(theta/2) omega - k sat(s/Phi), s = omega + 2 lam sin(theta/2)."""
    lam, k, phi, J = 0.2, 0.1, 0.002, plant.J_total
    law = cp.smc_law_single_axis(lam, k, phi, J)
    for th, om in [(math.radians(60), 0.0), (0.01, -0.02), (-0.3, 0.05)]:
        s = om + 2 * lam * math.sin(th / 2)
        tau = -lam * J * math.cos(th / 2) * om - k * max(-1, min(1, s / phi))
        t2, s2 = law(th, om)
        assert s2 == pytest.approx(s, rel=1e-12, abs=1e-15)
        assert t2 == pytest.approx(tau, rel=1e-10, abs=1e-14)


def test_voltages_never_exceed_the_limits(plant):
    ppf = cp.design_ppf(plant, zeta_c=0.4, kappa=0.9)
    law = cp.smc_law_single_axis(1.0, 1.0, 0.001, plant.J_total)
    run = cp.simulate_coupled(plant, law, ppf, math.radians(10), 6.0, v_limits=(-20.0, 30.0), max_step=0.05)
    assert run["V"].min() >= -20.0 and run["V"].max() <= 30.0
    assert run["V"].min() == pytest.approx(-20.0) or run["V"].max() == pytest.approx(30.0)   # it saturates


def test_ppf_damps_the_plate_and_keeps_the_slew(plant):
    law = cp.smc_law_single_axis(1.0, 1.0, 0.001, plant.J_total)
    off = cp.simulate_coupled(plant, law, None, math.radians(10), 15.0, max_step=0.05)
    on = cp.simulate_coupled(plant, law, cp.design_ppf(plant, 0.4, 0.5), math.radians(10), 15.0, max_step=0.05)
    late = off["t"] > 10
    assert np.abs(on["tip"][late]).max() < 0.5 * np.abs(off["tip"][late]).max()
    assert abs(on["theta"][-1]) < math.radians(0.1) and abs(off["theta"][-1]) < math.radians(0.1)


def test_designed_ppf_softening_and_metrics():
    """The designed split keeps the requested static softening, is stable (6.62 margin = 1 - kappa_s
    for the collocated pair) and damps mode 1 more than the equal share at the same softening;
    the oscillation metrics drop a quasi-static offset and read a sinusoid's peak-to-peak."""
    import math
    import numpy as np
    from flexsc.control import coupling_ppf as cp
    from flexsc.control import metrics as mt
    from flexsc.structures.piezo_plate import PiezoHubPlate
    om = 2 * np.pi * np.array([0.52, 3.27, 9.18])
    rs = np.array([1.4e-3, -8.1e-3, 2.1e-2])
    plant = PiezoHubPlate(J_total=10.0, omega=om, D=np.array([1.57, -0.37, 0.17]), tip=np.ones(3), root_strain=rs,
                          B_a=(3e-2 * rs)[:, None], zeta=0.01, patch_mass=0.0, omega_bare=om)
    p = cp.design_ppf_split(plant, 0.4, 0.5, n_steps=10, criterion="clamped_decay")
    assert math.isclose(cp.static_softening(plant, p), 0.5, rel_tol=1e-9)
    assert math.isclose(cp.stability_margin_662(plant, p), 0.5, rel_tol=1e-6)
    eq = cp.design_ppf(plant, 0.4, 0.5)
    assert cp.slowest_decay_rate(plant, p) >= cp.slowest_decay_rate(plant, eq) - 1e-12
    assert cp.clamped_closed_loop(plant, p).real.max() < 0
    t = np.arange(0, 20, 0.01)
    y = 3.0 + 0.5 * np.sin(2 * np.pi * t / 2.0)
    assert abs(mt.vibration_amplitude(t, y, 2.0) - 1.0) < 0.01
    assert abs(mt.oscillation_p2p_in_window(t, y, 5, 15, 2.0) - 1.0) < 0.01
    assert abs(mt.peak_to_peak_in_window(t, y, 5, 15) - 1.0) < 0.01
    # the trend of a ramp plus a sinusoid over one period is the ramp: detrend leaves the sinusoid
    ramp = 0.3 * t + 0.5 * np.sin(2 * np.pi * t / 2.0)
    inner = (t > 1.5) & (t < 18.5)
    np.testing.assert_allclose(mt.detrend(t, ramp, 2.0)[inner], 0.5 * np.sin(2 * np.pi * t[inner] / 2.0), atol=5e-3)


def test_linear_law_closed_loop_is_the_linearised_smc(plant):
    """A static linear law tau = -k_theta theta - c_theta omega (a controller without states)
    closes 6.65 to the same eigenvalues as the SMC linearised in the boundary layer."""
    from flexsc.control.hinf import Controller
    lam, k, phi, J = 0.2, 0.1, 0.002, plant.J_total
    ppf = cp.design_ppf(plant, zeta_c=0.4, kappa=0.5)
    K = Controller(np.zeros((0, 0)), np.zeros((0, 2)), np.zeros((1, 0)),
                   np.array([[-k * lam / phi, -(lam * J + k / phi)]]))
    lin = np.sort_complex(cp.coupled_closed_loop_linear(plant, ppf, cp.LinearAttitudeLaw(K)))
    smc = np.sort_complex(cp.coupled_closed_loop(plant, ppf, lam, k, phi, J))
    np.testing.assert_allclose(lin, smc, rtol=1e-9, atol=1e-9)


@pytest.mark.parametrize("backend", ["reference", "fast"])
def test_dynamic_law_simulation_is_the_matrix_exponential(plant, backend):
    """With a dynamic controller (one lag state), no saturation and the voltage inside its
    limits, simulate_coupled is the linear closed loop: theta(t) and the root strain equal
    expm(A_cl t) x0 (A_cl of coupled_closed_loop_linear's construction, checked independently),
    on either backend."""
    from scipy.linalg import expm

    from flexsc.control.hinf import Controller
    J = plant.J_total
    # lead-lag PD: tau = -kp theta - kd omega_f, omega_f' = (omega - omega_f) / T
    kp, kd, T = 0.05 * J, 0.4 * J, 0.05
    K = Controller(np.array([[-1.0 / T]]), np.array([[0.0, 1.0 / T]]), np.array([[-kd]]), np.array([[-kp, 0.0]]))
    law = cp.LinearAttitudeLaw(K)
    ppf = cp.design_ppf(plant, zeta_c=0.4, kappa=0.5)
    th0 = math.radians(1.0)
    run = cp.simulate_coupled(plant, law, ppf, th0, 8.0, v_limits=(-1e9, 1e9), max_step=0.05, output_step=0.5,
                              backend=backend)
    M, C, Kq = cp.second_order_matrices(plant, ppf)
    N = M.shape[0]
    A = np.block([[np.zeros((N, N)), np.eye(N)], [-np.linalg.solve(M, Kq), -np.linalg.solve(M, C)]])
    b = np.concatenate([np.zeros(N), np.linalg.solve(M, np.eye(N)[:, 0])])
    Acl = np.zeros((2 * N + 1, 2 * N + 1))
    Acl[:2 * N, :2 * N] = A + np.outer(b, [-kp] + [0.0] * (2 * N - 1))
    Acl[:2 * N, 2 * N] = -kd * b
    Acl[2 * N, N], Acl[2 * N, 2 * N] = 1.0 / T, -1.0 / T
    x0 = np.zeros(2 * N + 1)
    x0[0] = th0
    X = np.array([expm(Acl * t) @ x0 for t in run["t"]])
    np.testing.assert_allclose(run["theta"], X[:, 0], atol=1e-9 * th0 + 1e-12)
    # the strain to the integrator's absolute tolerance on eta (atol 1e-10 against |eta| ~ 1e-5)
    np.testing.assert_allclose(run["root_strain"], X[:, 1:1 + plant.n] @ plant.root_strain,
                               atol=1e-5 * np.abs(run["root_strain"]).max())
    assert np.isnan(run["s"]).all()
    ev = cp.coupled_closed_loop_linear(plant, ppf, law)
    np.testing.assert_allclose(np.sort_complex(ev), np.sort_complex(np.linalg.eigvals(Acl)), rtol=1e-9, atol=1e-12)


def test_free_hub_energy_norm_is_the_energy_of_the_impulse_response(plant):
    """free_hub_energy_norm (a Lyapunov solution) against the time integral of the plate's energy
    coordinates [Omega eta; eta'] after a short torque impulse on the free hub (torque_response,
    no drag): ||.||_2^2 = int |y|^2 dt for a unit impulse."""
    ppf = cp.ppf_from_gains(plant, 0.4, [2.0e5, 1.0e5])
    dt, T, width = 1e-3, 60.0, 1e-3
    tau = np.zeros(int(T / dt))
    tau[0] = 1.0 / width                       # impulse of 1 N m s over one step
    for p in (None, ppf):
        eta = cp.torque_response(plant, p, tau, dt)
        deta = np.gradient(eta, dt, axis=0)
        y2 = ((eta * plant.omega) ** 2).sum(axis=1) + (deta ** 2).sum(axis=1)
        energy = np.sqrt(np.trapezoid(y2, dx=dt))
        assert cp.free_hub_energy_norm(plant, p) == pytest.approx(energy, rel=2e-3)


def test_energy_criterion_prefers_the_mode_the_torque_excites(plant):
    """The free-hub energy split of a fixed softening is at least as good by its own criterion as
    the clamped-decay split and the equal share, and no worse than no PPF; an unstable loop is inf."""
    e = cp.design_ppf_split(plant, 0.4, 0.5, n_steps=10)
    d = cp.design_ppf_split(plant, 0.4, 0.5, n_steps=10, criterion="clamped_decay")
    eq = cp.design_ppf(plant, 0.4, 0.5)
    J = lambda p: cp.free_hub_energy_norm(plant, p)  # noqa: E731
    assert J(e) <= min(J(d), J(eq)) + 1e-15 and J(e) < J(None)
    assert math.isclose(cp.static_softening(plant, e), 0.5, rel_tol=1e-9)
    assert cp.free_hub_energy_norm(plant, cp.design_ppf(plant, 0.4, 1.5, B_s=plant.B_a[:, 0] * 30.0)) == math.inf
    with pytest.raises(ValueError, match="criterion"):
        cp.design_ppf_split(plant, 0.4, 0.5, criterion="largest")
