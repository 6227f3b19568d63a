"""The compiled hub-plate loops (flexsc.control.hub_plate_loop on flexsc.core.ode's DOP853):
the same runs as the reference solve_ivp code, and a kernel numba caches."""
import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from flexsc.control import attitude_smc as A
from flexsc.control import coupling_ppf as cp
from test_attitude_smc import synthetic_hub_plate
from test_piezo_plate import synthetic_plant

ROOT = Path(__file__).resolve().parents[1]


def _rel(a, b):
    return float(np.nanmax(np.abs(np.asarray(a) - np.asarray(b))) / np.nanmax(np.abs(a)))


@pytest.mark.parametrize("ppf_on, torque_limit", [(True, None), (False, 0.05)])
def test_coupled_slew_is_the_reference_run(ppf_on, torque_limit):
    """The 6.4 slew (SMC 6.67, PPF with saturated voltages, torque limit) on the compiled loop
    takes solve_ivp's steps: the same evaluation count and the histories to rounding."""
    plant = synthetic_plant()
    ppf = cp.design_ppf(plant, zeta_c=0.4, kappa=0.5) if ppf_on else None
    law = cp.smc_law_single_axis(0.2, 0.1, 0.002, plant.J_total, torque_limit=torque_limit)
    runs = {b: cp.simulate_coupled(plant, law, ppf, math.radians(10.0), 20.0, v_limits=(-200.0, 600.0),
                                   torque_limit=torque_limit, backend=b) for b in ("reference", "fast")}
    ref, fast = runs["reference"], runs["fast"]
    assert abs(fast["nfev"] - ref["nfev"]) <= 0.01 * ref["nfev"]
    for k in ("theta", "omega", "tip", "root_strain", "tau", "s") + (("V", "eps") if ppf_on else ()):
        assert _rel(ref[k], fast[k]) < 1e-6, k
    if ppf_on:
        assert fast["V"].min() >= -200.0 and fast["V"].max() <= 600.0


def test_adaptive_hub_plate_smc_is_as_accurate_as_the_reference_run():
    """6.3.2.1 with the adapted gain (its state integrated with the plant) and a torque limit:
    the corners of the saturated, adapted law part the two step sequences, so the histories of
    the compiled loop agree with the reference run's to the integration error: against the same
    run at rtol 1e-11, each history's error is at most 10x the reference's."""
    hp = synthetic_hub_plate()
    g = A.SmcGains(lam=0.2, k=0.05, phi=0.002, adaptive=True, gamma_k=1.0, k_max=0.2, torque_limit=0.08)

    def run(backend, **tol):
        return A.simulate_hub_plate(hp, g, theta0=math.radians(30.0), duration=20.0, backend=backend, **tol).data

    ref, fast, tight = run("reference"), run("fast"), run("reference", rtol=1e-11, atol=1e-14)
    assert ref["k_hat"][-1] > g.k                               # the gain did adapt
    assert np.abs(ref["tau"]).max() == pytest.approx(0.08)      # and the torque limit acts
    for k, v in tight.items():
        if np.abs(v).max() > 0:
            assert _rel(v, fast[k]) <= 10 * _rel(v, ref[k]) + 1e-9, k
        else:
            assert np.abs(fast[k]).max() < 1e-12, k


def test_fast_backend_refuses_another_method():
    with pytest.raises(ValueError, match="DOP853"):
        A.simulate_hub_plate(synthetic_hub_plate(), A.SmcGains(lam=0.2, k=0.1, phi=0.002), theta0=0.1,
                             duration=1.0, method="RK45", backend="fast")


def test_the_loop_kernel_is_loaded_from_numba_cache():
    """The compiled loop names its right-hand side through its parameters' type (not as an
    argument), so numba caches it: a second process loads it instead of compiling."""
    code = ("import sys, math; sys.path[:0] = [%r, %r]\n"
            "from flexsc.control import coupling_ppf as cp, hub_plate_loop as hl\n"
            "from test_piezo_plate import synthetic_plant\n"
            "p = synthetic_plant()\n"
            "cp.simulate_coupled(p, cp.smc_law_single_axis(0.2, 0.1, 0.002, p.J_total), None, 0.1, 1.0, backend='fast')\n"
            "print(sum(hl._integrate.stats.cache_hits.values()), sum(hl._integrate.stats.cache_misses.values()))\n"
            % (str(ROOT / "workflow"), str(ROOT / "tests")))
    runs = [subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True) for _ in range(2)]
    assert "Cannot cache" not in runs[0].stderr
    hits, misses = (int(x) for x in runs[1].stdout.split())
    assert (hits, misses) == (1, 0)
