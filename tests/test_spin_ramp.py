"""Time-varying spin (book 4.3.2.3): the fixed reduced real basis against the full FE model."""
import copy

import numpy as np
import pytest
import yaml
from threadpoolctl import threadpool_limits

from flexsc.structures.smart_beam import build_smart_beam
from flexsc.structures.spin_ramp import project, ramp, simulate_full_fe, simulate_ramp, static_tip_shape


@pytest.fixture(scope="module")
def sb(root):
    c = copy.deepcopy(yaml.safe_load(open(root / "config" / "config.yaml"))["smart_beam"])
    c["n_elements"] = 8
    return build_smart_beam(c)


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

    from flexsc.stages.smart_beam import interp_rows

    r = np.random.default_rng(5)
    xp = np.sort(r.uniform(0.0, 3.2, 7))
    fp = r.standard_normal((7, 5))
    xs = np.concatenate([xp, r.uniform(-0.5, 3.7, 2000)])
    for x in xs:
        ref = np.array([np.interp(x, xp, fp[:, j]) for j in range(fp.shape[1])])
        assert np.array_equal(interp_rows(x, xp, fp), ref), x
