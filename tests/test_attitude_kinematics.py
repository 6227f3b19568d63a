"""The package's one attitude convention (flexsc.spacecraft.kinematics: scalar-first Hamilton
quaternions, R body -> inertial) against scipy's Rotation as the independent reference: round
trips quaternion <-> DCM <-> MRP <-> Euler 3-2-1 and 1-2-3, composition, conjugate, shadow MRPs,
the quaternion rate.  scipy stores quaternions scalar LAST; the conversion is written out here."""
import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from flexsc.spacecraft import kinematics as kin

N = 200


def to_scipy(q):
    """Scalar-first (w, x, y, z) -> scipy's scalar-last (x, y, z, w)."""
    q = np.asarray(q, float)
    return np.concatenate([q[..., 1:], q[..., :1]], axis=-1)


def from_scipy(q):
    """scipy's scalar-last (x, y, z, w) -> scalar-first (w, x, y, z)."""
    q = np.asarray(q, float)
    return np.concatenate([q[..., 3:], q[..., :3]], axis=-1)


def same_attitude(p, q, atol=1e-12):
    """p = q or p = -q, row by row."""
    p, q = np.atleast_2d(p), np.atleast_2d(q)
    s = np.where(np.sum(p * q, axis=-1, keepdims=True) < 0, -1.0, 1.0)
    np.testing.assert_allclose(p, s * q, atol=atol)


@pytest.fixture(scope="module")
def quats():
    rng = np.random.default_rng(20240611)
    q = rng.normal(size=(N, 4))
    q /= np.linalg.norm(q, axis=1, keepdims=True)
    # half turns about each axis and identity: every branch of dcm_to_quat, the MRP shadow boundary
    special = np.array([[1.0, 0, 0, 0], [0, 1.0, 0, 0], [0, 0, 1.0, 0], [0, 0, 0, 1.0],
                        [np.cos(0.5 * np.pi * 0.999), 0, 0, np.sin(0.5 * np.pi * 0.999)]])
    return np.vstack([q, special])


def test_quaternion_to_dcm_is_scipys_matrix(quats):
    R = kin.quat_to_dcm(quats)
    np.testing.assert_allclose(R, Rotation.from_quat(to_scipy(quats)).as_matrix(), atol=1e-13)
    np.testing.assert_allclose(R @ np.swapaxes(R, -1, -2), np.broadcast_to(np.eye(3), R.shape), atol=1e-13)
    np.testing.assert_allclose(np.linalg.det(R), 1.0, atol=1e-13)
    # body -> inertial: the body x axis of a +90 deg yaw points along inertial y
    q_yaw = kin.axis_quat(2, np.pi / 2)
    np.testing.assert_allclose(kin.quat_to_dcm(q_yaw) @ [1.0, 0, 0], [0, 1.0, 0], atol=1e-15)


def test_dcm_round_trip(quats):
    R = kin.quat_to_dcm(quats)
    q = kin.dcm_to_quat(R)
    assert np.all(q[:, 0] >= 0)
    same_attitude(q, quats)
    same_attitude(q, from_scipy(Rotation.from_matrix(R).as_quat()))
    np.testing.assert_allclose(kin.quat_to_dcm(q), R, atol=1e-13)


def test_composition_is_the_product_of_dcms(quats):
    rng = np.random.default_rng(11)
    for i, j in rng.integers(0, len(quats), size=(50, 2)):
        p, q = quats[i], quats[j]
        pq = kin.quat_multiply(p, q)
        np.testing.assert_allclose(np.linalg.norm(pq), 1.0, atol=1e-14)
        np.testing.assert_allclose(kin.quat_to_dcm(pq), kin.quat_to_dcm(p) @ kin.quat_to_dcm(q), atol=1e-13)
        ref = Rotation.from_quat(to_scipy(p)) * Rotation.from_quat(to_scipy(q))
        same_attitude(pq, from_scipy(ref.as_quat()))
    # not commutative: q_x (x) q_y != q_y (x) q_x
    a, b = kin.axis_quat(0, 0.3), kin.axis_quat(1, 0.4)
    assert not np.allclose(kin.quat_multiply(a, b), kin.quat_multiply(b, a))


def test_conjugate_is_the_inverse(quats):
    qc = kin.quat_conjugate(quats)
    np.testing.assert_allclose(kin.quat_to_dcm(qc), np.swapaxes(kin.quat_to_dcm(quats), -1, -2), atol=1e-13)
    same_attitude(qc, from_scipy(Rotation.from_quat(to_scipy(quats)).inv().as_quat()))
    for q, c in zip(quats[:20], qc[:20]):
        np.testing.assert_allclose(kin.quat_multiply(q, c), [1.0, 0, 0, 0], atol=1e-15)
        np.testing.assert_allclose(kin.quat_multiply(c, q), [1.0, 0, 0, 0], atol=1e-15)


def test_principal_angle_is_scipys_magnitude(quats):
    qd = quats[7]
    ref = (Rotation.from_quat(to_scipy(qd)).inv() * Rotation.from_quat(to_scipy(quats))).magnitude()
    np.testing.assert_allclose(kin.principal_angle(quats, qd), ref, atol=1e-7)     # arccos near 0
    np.testing.assert_allclose(kin.principal_angle(-quats, qd), ref, atol=1e-7)    # q and -q


def test_axis_quaternions_are_rotation_vectors():
    rng = np.random.default_rng(2)
    for angle in rng.uniform(-2 * np.pi, 2 * np.pi, 10):
        for axis in range(3):
            ref = Rotation.from_rotvec(angle * np.eye(3)[axis]).as_quat()
            np.testing.assert_allclose(kin.axis_quat(axis, angle), from_scipy(ref), atol=1e-15)
        e = rng.normal(size=3)
        e /= np.linalg.norm(e)
        same_attitude(kin.axis_angle_to_quat(e, angle), from_scipy(Rotation.from_rotvec(angle * e).as_quat()))


def test_mrp_round_trip_and_scipy(quats):
    s = kin.quat_to_mrp(quats)
    assert np.all(np.linalg.norm(s, axis=1) <= 1 + 1e-12)                       # the short set
    np.testing.assert_allclose(s, Rotation.from_quat(to_scipy(quats)).as_mrp(), atol=1e-12)
    same_attitude(kin.mrp_to_quat(s), quats)
    for si, qi in zip(s, quats):
        R = kin.mrp_to_dcm(si)
        np.testing.assert_allclose(R, kin.quat_to_dcm(qi), atol=1e-12)
        np.testing.assert_allclose(R, Rotation.from_mrp(si).as_matrix(), atol=1e-12)
    # the long set (q0 < 0 kept) is the shadow of the short one
    ok = (quats[:, 0] != 0) & (np.abs(quats[:, 0]) < 0.999)           # not identity, not a half turn
    long = kin.quat_to_mrp(np.where(quats[ok, :1] > 0, -quats[ok], quats[ok]), short=False)
    assert np.all(np.linalg.norm(long, axis=1) > 1)
    np.testing.assert_allclose(long, kin.shadow(s[ok]), rtol=1e-10, atol=1e-12)


def test_shadow_set_is_the_same_attitude():
    rng = np.random.default_rng(3)
    e = rng.normal(size=(N, 3))
    e /= np.linalg.norm(e, axis=1, keepdims=True)
    phi = rng.uniform(-2 * np.pi + 1e-3, 2 * np.pi - 1e-3, N)
    s = e * np.tan(phi / 4)[:, None]
    ss = kin.shadow(s)
    np.testing.assert_allclose(np.linalg.norm(s, axis=1) * np.linalg.norm(ss, axis=1), 1.0, rtol=1e-12)
    sw = kin.shadow_switch(s)
    assert np.all(np.linalg.norm(sw, axis=1) <= 1 + 1e-12)
    for a, b, c in zip(s, ss, sw):
        R = Rotation.from_mrp(a).as_matrix()
        np.testing.assert_allclose(kin.mrp_to_dcm(b), R, atol=1e-10)
        np.testing.assert_allclose(kin.mrp_to_dcm(c), R, atol=1e-10)
        np.testing.assert_allclose(Rotation.from_mrp(b).as_matrix(), R, atol=1e-10)


def _angles(rng, n):
    """Euler angles away from gimbal lock: |middle angle| < 85 deg."""
    a = rng.uniform(-np.pi, np.pi, (n, 3))
    a[:, 1] = rng.uniform(-np.radians(85), np.radians(85), n)
    return a


def test_euler_321_round_trip_and_scipy():
    rng = np.random.default_rng(4)
    E = _angles(rng, N)                                   # (roll, pitch, yaw)
    q = np.array([kin.euler321_to_quat(*e) for e in E])
    # R = Rz(yaw) Ry(pitch) Rx(roll): scipy intrinsic "ZYX" of (yaw, pitch, roll), extrinsic "xyz"
    ref = Rotation.from_euler("ZYX", E[:, ::-1])
    same_attitude(q, from_scipy(ref.as_quat()))
    same_attitude(q, from_scipy(Rotation.from_euler("xyz", E).as_quat()))
    R = kin.quat_to_dcm(q)
    np.testing.assert_allclose(R, ref.as_matrix(), atol=1e-13)
    np.testing.assert_allclose(kin.dcm_to_euler321(R), E, atol=1e-10)
    np.testing.assert_allclose(kin.dcm_to_euler321(R), ref.as_euler("ZYX")[:, ::-1], atol=1e-10)
    # Table 6.2 target (guide 2.4)
    np.testing.assert_allclose(kin.euler321_to_quat(*np.radians([60.0, 45.0, 30.0])),
                               [0.8224, 0.3604, 0.4397, 0.0223], atol=1e-4)


def test_euler_123_round_trip_and_scipy():
    rng = np.random.default_rng(5)
    E = _angles(rng, N)                                   # (a1, a2, a3)
    q = np.array([kin.euler123_to_quat(*e) for e in E])
    ref = Rotation.from_euler("XYZ", E)                   # R = Rx(a1) Ry(a2) Rz(a3), intrinsic
    same_attitude(q, from_scipy(ref.as_quat()))
    R = kin.quat_to_dcm(q)
    np.testing.assert_allclose(R, ref.as_matrix(), atol=1e-13)
    np.testing.assert_allclose(kin.dcm_to_euler123(R), E, atol=1e-10)
    np.testing.assert_allclose(kin.dcm_to_euler123(R), ref.as_euler("XYZ"), atol=1e-10)


def test_full_round_trip_through_every_representation():
    rng = np.random.default_rng(6)
    for e in _angles(rng, 50):
        q = kin.euler321_to_quat(*e)
        s = kin.quat_to_mrp(kin.dcm_to_quat(kin.quat_to_dcm(q)))
        q2 = kin.dcm_to_quat(kin.mrp_to_dcm(s))
        np.testing.assert_allclose(kin.dcm_to_euler321(kin.quat_to_dcm(q2)), e, atol=1e-10)
        a = kin.dcm_to_euler123(kin.quat_to_dcm(q2))
        same_attitude(kin.euler123_to_quat(*a), q)


def test_quaternion_rate_and_omega_matrix(quats):
    rng = np.random.default_rng(8)
    for q in quats[:30]:
        w = rng.normal(size=3)
        qd = kin.quat_rate(q, w)
        np.testing.assert_allclose(qd, 0.5 * kin.omega_matrix(w) @ q, atol=1e-15)
        np.testing.assert_allclose(qd, 0.5 * kin.quat_multiply(q, np.r_[0.0, w]), atol=1e-15)
        # constant body rate: q(t) = q (x) exp(w t / 2), scipy's R(q) * R(rotvec w t)
        h = 1e-5

        def exact(t, q=q, w=w):
            return from_scipy((Rotation.from_quat(to_scipy(q)) * Rotation.from_rotvec(w * t)).as_quat())

        a, b = exact(-h), exact(h)
        b = b if b @ a > 0 else -b
        a = a if a @ q > 0 else -a
        b = b if b @ q > 0 else -b
        np.testing.assert_allclose((b - a) / (2 * h), qd, atol=1e-8)
