"""Sliding-mode control in complex mode space (book 4.4): regular form, sliding poles,
saturated reaching, comparison run with the LQR."""
import copy

import numpy as np
import pytest

from flexsc.control.smc import real_coordinates, smc_control
from flexsc.stages.smart_beam import _smc_setup, smc_data, smc_simulations


@pytest.fixture(scope="module")
def cfg(smart_beam_cfg):
    c = copy.deepcopy(smart_beam_cfg)
    c["smc"]["t_end"] = 15.0
    return c


def test_regular_form_and_sliding_poles(cfg):
    rm, Q0, x0, d = _smc_setup(cfg)
    Ar, Br, W, Wi = real_coordinates(rm.A, rm.B)
    Bt = d["T"] @ Br
    assert np.abs(Bt[: d["k1"]]).max() <= 1e-10 * np.abs(Bt).max()
    np.testing.assert_allclose(np.sort(d["sliding_eig"].real), np.sort(cfg["smc"]["sliding_poles"]), rtol=1e-6)
    # the control is real and saturated
    u, sigma = smc_control(d, 100 * x0, cfg["smc"]["k"], cfg["smc"]["Phi"], cfg["smc"]["lam"], cfg["voltage_limit"])
    assert u.dtype.kind == "f" and np.abs(u).max() <= cfg["voltage_limit"]


def test_closed_loop_stable_and_run_converges(cfg):
    data, attrs = smc_data(cfg)
    assert attrs["max_real_eig"] < 0 and attrs["lqr_riccati_residual"] < 1e-8
    out = smc_simulations(cfg, data["lqr"]["K"].value)
    for law in ("smc", "lqr"):
        tip, u = out[law]["tip"].value, out[law]["u"].value
        assert np.abs(u).max() <= cfg["voltage_limit"]
        assert np.abs(tip[-1, :2]).max() < 0.02 * np.abs(tip[:, :2]).max()
