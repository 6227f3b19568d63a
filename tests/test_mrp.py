"""MRP kinematics (book 6.3.1.1, rebuilt in CH6_7_GUIDE 2.1): against quaternion kinematics,
the shadow-set switch, G G^-1 = I, the single-axis forms.  The conversions themselves are
checked against scipy in test_attitude_kinematics.py."""
import numpy as np
import pytest
from scipy.integrate import solve_ivp

from flexsc.spacecraft import kinematics as kin
from flexsc.spacecraft import mrp
from flexsc.spacecraft.kinematics import quat_to_dcm


def _omega(t):
    """A tumble: several rad/s about varying axes, several full turns in 4 s."""
    return np.array([2.0 + np.sin(1.3 * t), -1.5 * np.cos(0.7 * t), 3.0 * np.sin(0.4 * t + 0.5)])


def test_mrp_against_quaternion_after_random_tumble():
    rng = np.random.default_rng(7)
    q0 = rng.normal(size=4)
    q0 /= np.linalg.norm(q0)
    s0 = kin.quat_to_mrp(q0)
    T = 4.0
    qs = solve_ivp(lambda t, q: kin.quat_rate(q, _omega(t)), (0, T), q0, rtol=1e-11, atol=1e-12, dense_output=True)
    assert qs.status == 0
    # MRP integrated in segments with the shadow switch between them (|sigma| <= 1)
    t, s, R_mrp = 0.0, s0, []
    checks = np.linspace(0.5, T, 8)
    for tc in checks:
        while t < tc - 1e-12:
            t1 = min(tc, t + 0.05)
            sol = solve_ivp(lambda tt, x: mrp.mrp_rate(x, _omega(tt)), (t, t1), s, rtol=1e-11, atol=1e-12)
            assert sol.status == 0
            s = kin.shadow_switch(sol.y[:, -1])
            t = t1
        R_mrp.append(kin.mrp_to_dcm(s))
    for tc, R in zip(checks, R_mrp):
        q = qs.sol(tc)
        np.testing.assert_allclose(R, quat_to_dcm(q / np.linalg.norm(q)), atol=1e-8)
    # the tumble really turned through more than 360 deg (the shadow switch was exercised)
    assert np.trapezoid(np.linalg.norm([_omega(x) for x in np.linspace(0, T, 400)], axis=1), np.linspace(0, T, 400)) > 4 * np.pi


def test_shadow_switch_is_continuous_in_attitude():
    rng = np.random.default_rng(1)
    for _ in range(20):
        e = rng.normal(size=3)
        e /= np.linalg.norm(e)
        for phi in (np.radians(179.0), np.radians(181.0), np.radians(300.0)):
            s = e * np.tan(phi / 4)
            ss = kin.shadow(s)
            np.testing.assert_allclose(kin.mrp_to_dcm(ss), kin.mrp_to_dcm(s), atol=1e-12)
            sw = kin.shadow_switch(s)
            assert np.linalg.norm(sw) <= 1.0 + 1e-12
            np.testing.assert_allclose(kin.mrp_to_dcm(sw), kin.mrp_to_dcm(s), atol=1e-12)
        # across the switch surface |sigma| = 1 (phi = 180 deg) the DCM is continuous
        a = kin.shadow_switch(e * np.tan(np.radians(180 - 1e-6) / 4))
        b = kin.shadow_switch(e * np.tan(np.radians(180 + 1e-6) / 4))
        np.testing.assert_allclose(kin.mrp_to_dcm(a), kin.mrp_to_dcm(b), atol=1e-7)


def test_G_times_G_inv_is_identity_and_derivative():
    rng = np.random.default_rng(3)
    for _ in range(20):
        s = rng.normal(size=3) * rng.uniform(0.05, 2.0)
        np.testing.assert_allclose(mrp.G(s) @ mrp.G_inv(s), np.eye(3), atol=1e-12)
        sd = rng.normal(size=3)
        h = 1e-6
        num = (mrp.G_inv(s + h * sd) - mrp.G_inv(s - h * sd)) / (2 * h)
        np.testing.assert_allclose(mrp.G_inv_dot(s, sd), num, atol=1e-6 * max(1.0, np.abs(num).max()))


def test_conversions_and_single_axis():
    rng = np.random.default_rng(5)
    for _ in range(10):
        q = rng.normal(size=4)
        q /= np.linalg.norm(q)
        s = kin.quat_to_mrp(q)
        assert np.linalg.norm(s) <= 1 + 1e-12
        np.testing.assert_allclose(kin.mrp_to_dcm(s), quat_to_dcm(q), atol=1e-12)
        np.testing.assert_allclose(quat_to_dcm(kin.mrp_to_quat(s)), quat_to_dcm(q), atol=1e-12)
    # sigma = e tan(phi/4); 60 deg -> 0.2680 (L2545); G^-1 sigma = 2 sin(theta/2)
    th = np.radians(60.0)
    s = kin.quat_to_mrp([np.cos(th / 2), 0, np.sin(th / 2), 0])
    assert s[1] == pytest.approx(np.tan(th / 4)) and abs(s[1] - 0.2680) < 1e-4
    assert (mrp.G_inv(s) @ s)[1] == pytest.approx(2 * np.sin(th / 2))
    assert mrp.G(s)[1, 1] == pytest.approx((1 + s[1] ** 2) / 4)


def test_relative_mrp_and_euler_table_6_2():
    qd = kin.euler321_to_quat(*np.radians([60.0, 45.0, 30.0]))
    np.testing.assert_allclose(qd, [0.8224, 0.3604, 0.4397, 0.0223], atol=1e-4)       # guide 2.4
    np.testing.assert_allclose(kin.quat_to_mrp(qd), [0.198, 0.241, 0.012], atol=1e-3)
    q123 = kin.euler123_to_quat(*np.radians([60.0, 45.0, 30.0]))
    np.testing.assert_allclose(q123, [0.7233, 0.5320, 0.2006, 0.3919], atol=1e-4)
    s, sd = kin.quat_to_mrp(q123), kin.quat_to_mrp(qd)
    se = mrp.mrp_relative(s, sd)
    np.testing.assert_allclose(kin.mrp_to_dcm(se), kin.mrp_to_dcm(sd).T @ kin.mrp_to_dcm(s), atol=1e-12)
    assert kin.principal_angle(qd, qd) == pytest.approx(0.0, abs=1e-7)
    assert kin.principal_angle(np.array([1.0, 0, 0, 0]), qd) == pytest.approx(4 * np.arctan(np.linalg.norm(sd)))
