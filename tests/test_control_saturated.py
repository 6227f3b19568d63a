"""Saturated control (book 4.2.2-4.2.3.2): low-gain Riccati solutions, nested ellipsoids,
inputs inside the saturation, Case III settles fastest."""
import copy

import numpy as np
import pytest

from flexsc.control.saturated import ellipsoid_inside, low_gain
from flexsc.stages.smart_beam import _sat_setup, saturated_data, saturated_simulations


@pytest.fixture(scope="module")
def cfg(smart_beam_cfg):
    c = copy.deepcopy(smart_beam_cfg)
    c["saturated"]["t_end"] = 25.0
    return c


@pytest.fixture(scope="module")
def sims(cfg):
    return {k: {kk: vv.value for kk, vv in v.items()} for k, v in saturated_simulations(cfg).items()}


def test_low_gain_properties(cfg):
    rm, Q0, x0, levels = _sat_setup(cfg)
    Ps = []
    for eps in (1e-6, 1e-4, 1e-2):
        K, P, c, eig, res = low_gain(rm.A, rm.B, Q0, cfg["voltage_limit"], eps)
        assert res < 1e-8 and np.all(eig.real < 0)
        Ps.append(P)
    # dP/deps > 0 and P -> 0 with eps (Lemma 4.2)
    assert np.all(np.linalg.eigvalsh(Ps[1] - Ps[0]) > 0) and np.all(np.linalg.eigvalsh(Ps[2] - Ps[1]) > 0)
    assert np.linalg.norm(Ps[0]) < 1e-2 * np.linalg.norm(Ps[2])
    # x0 on the boundary of the first ellipsoid, the ellipsoids nested (Eq 4.34)
    L0 = levels[0]
    assert np.real(x0.conj() @ L0["P"] @ x0) == pytest.approx(L0["c"], rel=1e-6)
    assert all(ellipsoid_inside(levels[i + 1], levels[i]) for i in range(len(levels) - 1))


def test_design_artefact(cfg):
    data, attrs = saturated_data(cfg)
    assert attrs["max_real_eig"] < 0 and attrs["max_riccati_residual"] < 1e-8 and attrs["ellipsoids_nested"]


def test_inputs_never_exceed_saturation(sims, cfg):
    for case, s in sims.items():
        assert np.abs(s["u_unsat"]).max() <= cfg["voltage_limit"], case
        assert np.abs(s["u"]).max() <= cfg["voltage_limit"], case


def test_case_3_settles_fastest(sims):
    t = {c: s["settling_time"] for c, s in sims.items()}
    assert t["case_3"] < t["case_2"] < t["case_1"]
    assert np.all(sims["case_3"]["alpha"] >= 0) and sims["case_3"]["alpha"].max() > 0
    assert np.all(np.diff(sims["case_2"]["level"]) >= 0)        # levels are only ever raised
