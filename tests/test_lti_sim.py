"""The exact zero-order-hold simulation (flexsc.control.lti_sim.simulate_lti): the compiled step
recursion against the closed-form response and against numpy's step-by-step recursion."""
import numpy as np
import pytest

from flexsc.control.lti_sim import simulate_lti, zoh


def test_held_step_response_of_a_damped_oscillator_is_exact():
    # x'' + 2 z w x' + w^2 x = f, f = 1 from rest: x = (1 - e^{-z w t}(cos wd t + z w / wd sin wd t)) / w^2
    w, z, dt, n = 2.0 * np.pi * 0.5, 0.05, 0.01, 3000
    A = np.array([[0.0, 1.0], [-w * w, -2 * z * w]])
    Z = simulate_lti(A, np.array([[0.0], [1.0]]), np.zeros(2), np.ones((n, 1)), dt)
    t = dt * np.arange(n + 1)
    wd = w * np.sqrt(1 - z * z)
    x = (1 - np.exp(-z * w * t) * (np.cos(wd * t) + z * w / wd * np.sin(wd * t))) / w ** 2
    np.testing.assert_allclose(Z[:, 0], x, rtol=0, atol=1e-12 * np.abs(x).max())


@pytest.mark.parametrize("complex_state", [False, True])
def test_compiled_recursion_follows_the_step_map(complex_state):
    rng = np.random.default_rng(5)
    n, m, steps, dt = 7, 2, 500, 0.02
    A = rng.standard_normal((n, n)) - 3.0 * np.eye(n)
    B = rng.standard_normal((n, m))
    z0 = rng.standard_normal(n)
    if complex_state:
        A = A + 1j * rng.standard_normal((n, n))
        z0 = z0 + 1j * rng.standard_normal(n)
    f = rng.standard_normal((steps, m))
    Z = simulate_lti(A, B, z0, f, dt)
    Ad, Bd = zoh(A, B, dt)
    R = np.empty_like(Z)
    R[0] = z0
    for k in range(steps):
        R[k + 1] = Ad @ R[k] + Bd @ f[k]
    assert Z.dtype == (np.complex128 if complex_state else np.float64)
    np.testing.assert_allclose(Z, R, rtol=0, atol=1e-13 * np.abs(R).max())
