"""flexsc.core.tableaus: the Butcher tableaus of the compiled integrators are scipy's, bit for bit
(the compiled DOP853 of flexsc.spacecraft.fast and RK45 of flexsc.structures.spin_ramp_fast take
scipy's steps only with scipy's floats), and no module of the package reads scipy's private
``_ivp`` modules.  Only this test imports them."""
import ast
from pathlib import Path

import numpy as np
import pytest
from scipy.integrate._ivp import dop853_coefficients as scipy_dop853
from scipy.integrate._ivp.rk import DOP853 as ScipyDOP853
from scipy.integrate._ivp.rk import RK45 as ScipyRK45

from flexsc.core import tableaus as tb

PKG = Path(__file__).resolve().parents[1] / "workflow" / "flexsc"


def _same(ours, theirs):
    ours, theirs = np.asarray(ours), np.asarray(theirs)
    return ours.dtype == theirs.dtype and ours.shape == theirs.shape and np.array_equal(ours, theirs)


@pytest.mark.parametrize("name", ["C", "A", "B", "E", "P"])
def test_rk45_arrays_are_scipys(name):
    assert _same(getattr(tb, "RK45_" + name), getattr(ScipyRK45, name))


def test_rk45_orders_and_stages_are_scipys():
    assert tb.RK45_N_STAGES == ScipyRK45.n_stages
    assert tb.RK45_ORDER == ScipyRK45.order
    assert tb.RK45_ERROR_ESTIMATOR_ORDER == ScipyRK45.error_estimator_order


@pytest.mark.parametrize("name", ["C", "A", "B", "E3", "E5", "D"])
def test_dop853_arrays_are_scipys(name):
    assert _same(getattr(tb, "DOP853_" + name), getattr(scipy_dop853, name))


def test_dop853_orders_and_stages_are_scipys():
    assert tb.DOP853_N_STAGES == scipy_dop853.N_STAGES == ScipyDOP853.n_stages
    assert tb.DOP853_N_STAGES_EXTENDED == scipy_dop853.N_STAGES_EXTENDED
    assert tb.DOP853_INTERPOLATOR_POWER == scipy_dop853.INTERPOLATOR_POWER
    assert tb.DOP853_ORDER == ScipyDOP853.order
    assert tb.DOP853_ERROR_ESTIMATOR_ORDER == ScipyDOP853.error_estimator_order


def test_the_integrators_read_these_tableaus():
    """The compiled integrators' module-level coefficients are the tableaus of flexsc.core."""
    from flexsc.core import ode as fast
    from flexsc.structures import spin_ramp_fast

    ns = tb.DOP853_N_STAGES
    for ours, theirs in ((fast._A, tb.DOP853_A[:ns, :ns]), (fast._B, tb.DOP853_B), (fast._C, tb.DOP853_C[:ns]),
                         (fast._E3, tb.DOP853_E3), (fast._E5, tb.DOP853_E5), (fast._DD, tb.DOP853_D),
                         (fast._AX, tb.DOP853_A[ns + 1:]), (fast._CX, tb.DOP853_C[ns + 1:]),
                         (spin_ramp_fast._A, tb.RK45_A), (spin_ramp_fast._B, tb.RK45_B),
                         (spin_ramp_fast._C, tb.RK45_C), (spin_ramp_fast._E, tb.RK45_E),
                         (spin_ramp_fast._P, tb.RK45_P)):
        assert _same(ours, theirs)
    assert fast.DOP853_ERR_EXP == -1.0 / (tb.DOP853_ERROR_ESTIMATOR_ORDER + 1)
    assert spin_ramp_fast.ERR_EXP == -1.0 / (tb.RK45_ERROR_ESTIMATOR_ORDER + 1)


def test_the_tableaus_are_read_only():
    for name in dir(tb):
        value = getattr(tb, name)
        if isinstance(value, np.ndarray):
            assert not value.flags.writeable, name


def test_no_module_of_the_package_imports_scipy_private_modules():
    bad = []
    for path in sorted(PKG.rglob("*.py")):
        for node in ast.walk(ast.parse(path.read_text())):
            mods = [a.name for a in node.names] if isinstance(node, ast.Import) else \
                [node.module] if isinstance(node, ast.ImportFrom) and node.module and not node.level else []
            bad += [f"{path.relative_to(PKG)}: {m}" for m in mods
                    if m.split(".")[0] == "scipy" and any(part.startswith("_") for part in m.split("."))]
    assert not bad, bad
