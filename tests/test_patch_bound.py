"""The patch's voltage channel of the free-hub loop 6.65 and the least-oscillation voltage (7.4
evidence, flexsc.control.patch_bound): the static response to a held voltage, the programme's
optimum against every feasible voltage tried, its limits and bounds honoured."""
import math

import numpy as np
import pytest

from flexsc.control import coupling_ppf as cp
from flexsc.control import metrics as mt
from flexsc.control import patch_bound as pb
from test_piezo_plate import synthetic_plant


@pytest.fixture(scope="module")
def plant():
    return synthetic_plant()


@pytest.fixture(scope="module")
def slew(plant):
    """A reaching-like torque (a step to 0.1 N m, then half of it reversed) held over 0.01 s, 12 s."""
    dt = 0.01
    tau = np.r_[np.full(600, 0.1), np.full(600, -0.05)]
    return dt, tau, 2 * math.pi / plant.omega[0], (0.0, 12.0)


def test_held_voltage_settles_to_the_static_deflection(plant):
    """A voltage held on the free hub with drag: the plate settles to eta = Omega^-2 B_a V (the
    hub's inertial load vanishes once it stops turning), and the response is linear in V."""
    dt, n, V = 0.01, 60000, 100.0
    eta = cp.torque_response(plant, None, np.zeros(n), dt, drag=0.5, voltage=np.full(n, V))
    np.testing.assert_allclose(eta[-1], plant.B_a[:, 0] * V / plant.omega**2, rtol=1e-6)
    tau = np.r_[np.full(300, 0.1), np.zeros(n - 300)]
    both = cp.torque_response(plant, None, tau, dt, 0.5, voltage=np.full(n, V))
    np.testing.assert_allclose(both, cp.torque_response(plant, None, tau, dt, 0.5) + eta, atol=1e-12 * np.abs(both).max())


def test_least_oscillation_voltage_beats_every_feasible_voltage_tried(plant, slew):
    """The programme's optimum is no worse than no voltage, than the static voltage that carries
    mode 1's inertial load (V = D_1 tau / (J B_a1) per step), or than 20 seeded random voltage
    histories within the limits; the simulated optimum is the programme's value."""
    dt, tau, period, window = slew
    hold, lim = 0.2, (-500.0, 1500.0)
    r = pb.least_oscillation_voltage(plant, tau, dt, hold, lim, period, window)
    assert r["voltage"].min() >= lim[0] and r["voltage"].max() <= lim[1]
    assert r["osc"] == pytest.approx(r["lp"], abs=1e-6 * r["osc_ref"])
    assert r["osc"] < 0.9 * r["osc_ref"]
    m, nv = 20, tau.size // 20
    t = dt * np.arange(tau.size + 1)

    def osc(V):
        e = cp.torque_response(plant, None, tau, dt, 0.0, voltage=np.repeat(V, m)) @ plant.root_strain
        return mt.oscillation_p2p_in_window(t, e, *window, period)

    carry = np.clip(plant.D[0] * tau[::m] / (plant.J_total * plant.B_a[0, 0]), *lim)
    rng = np.random.default_rng(7)
    for V in [np.zeros(nv), carry] + [rng.uniform(*lim, nv) * 0.2 for _ in range(20)]:
        assert r["osc"] <= osc(V) * (1 + 1e-9)


def test_strain_bound_and_voltage_limits_are_honoured(plant, slew):
    """With the strain bound the strain's peak-to-peak stays within it; a tighter voltage limit
    cannot do better than a looser one; a vanishing one leaves the loop without voltage."""
    dt, tau, period, window = slew
    free = pb.least_oscillation_voltage(plant, tau, dt, 0.2, (-500.0, 1500.0), period, window)
    tight = pb.least_oscillation_voltage(plant, tau, dt, 0.2, (-500.0, 1500.0), period, window, strain_bound=1.0)
    assert tight["p2p"] <= tight["p2p_ref"] * (1 + 1e-6) and tight["osc"] >= free["osc"] * (1 - 1e-6)
    small = pb.least_oscillation_voltage(plant, tau, dt, 0.2, (-5.0, 5.0), period, window)
    assert small["osc"] >= free["osc"] * (1 - 1e-6) and np.abs(small["voltage"]).max() <= 5.0
    none = pb.least_oscillation_voltage(plant, tau, dt, 0.2, (-1e-9, 1e-9), period, window)
    assert none["osc"] == pytest.approx(none["osc_ref"], rel=1e-6)


def test_hold_must_be_a_multiple_of_the_torque_step(plant, slew):
    dt, tau, period, window = slew
    with pytest.raises(ValueError, match="multiple"):
        pb.least_oscillation_voltage(plant, tau, dt, 0.015, (-500.0, 1500.0), period, window)
