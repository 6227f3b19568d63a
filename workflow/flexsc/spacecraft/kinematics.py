"""Attitude kinematics of the spacecraft: the cross-product matrix, the wing rotation R_x (book
Eq 2.115), and the one home of the package's attitude representations (quaternions, DCMs,
MRPs, Euler angles) and their conversions.

Convention (every module of the package follows it; book 2.4, Eq 2.109-2.115, 6.3):

- Quaternions are Hamilton quaternions stored **scalar first**, q = [q0, q1, q2, q3] =
  [cos(phi/2), e sin(phi/2)] for the rotation of the body frame from the inertial frame by phi
  about the unit axis e.  Product (:func:`quat_multiply`):
  p (x) q = [p0 q0 - p_v . q_v, p0 q_v + q0 p_v + p_v x q_v].  q and -q are the same attitude.
- R(q) (:func:`quat_to_dcm`) maps body components to inertial components, v_I = R(q) v_B, and
  composes like the product: R(p (x) q) = R(p) R(q), R(q*) = R(q)^T.
- Body rate omega in body axes: q' = 1/2 q (x) [0, omega] = 1/2 Omega(omega) q
  (:func:`quat_rate`, :func:`omega_matrix`).
- MRPs sigma = q_v / (1 + q0) = e tan(phi/4) (Schaub & Junkins; book 6.3.1.1 is lost, rebuilt
  in CH6_7_GUIDE section 2.1), the same R as the quaternion (:func:`mrp_to_dcm`); the shadow set
  -sigma / |sigma|^2 is the same attitude with phi -> phi - 2 pi sign(phi).  Their differential
  kinematics sigma' = G(sigma) omega, used by the sliding-mode law, is in :mod:`.mrp`.
- Euler angles (targets and plots only; attitude is integrated as a quaternion): 3-2-1
  (roll, pitch, yaw) with R = R_z(yaw) R_y(pitch) R_x(roll), and 1-2-3 with
  R = R_x(a1) R_y(a2) R_z(a3), where R_x(a) = [[1, 0, 0], [0, c, -s], [0, s, c]] (and R_y,
  R_z alike) are the elementary rotations of the body -> inertial matrix.  :func:`Rx`, the wing
  frame's matrix of Eq 2.115, is the transpose R_x(gamma)^T (it maps body to wing components).
- scipy's ``Rotation`` stores quaternions scalar last: convert where it is used
  (``scalar_first=True``, as :mod:`flexsc.shaping.slew` does).

Kernels that keep their own copy of a formula of this module for their floating-point results
or because they are compiled (each says so): the quaternion rate of
``flexsc.spacecraft.fast.rhs_core`` (numba) and the solver layout of the attitude end-state
constraint in ``flexsc.shaping.shapers``.
"""
from __future__ import annotations

import numpy as np

__all__ = ["E_X", "skew", "Rx", "dRx", "quat_multiply", "quat_conjugate", "quat_rate", "omega_matrix",
           "axis_quat", "axis_angle_to_quat", "principal_angle", "quat_to_dcm", "dcm_to_quat",
           "euler321_to_quat", "euler123_to_quat", "dcm_to_euler321", "dcm_to_euler123", "quat_to_mrp",
           "mrp_to_quat", "mrp_to_dcm", "shadow", "shadow_switch"]

E_X = np.array([1.0, 0.0, 0.0])


def skew(v) -> np.ndarray:
    """Cross-product matrix: skew(a) @ b = a x b."""
    x, y, z = v
    return np.array([[0.0, -z, y], [z, 0.0, -x], [-y, x, 0.0]])


def Rx(g: float) -> np.ndarray:
    """Body -> wing-frame rotation about x by gamma (Eq 2.115 with phi_s = gamma)."""
    c, s = np.cos(g), np.sin(g)
    return np.array([[1.0, 0.0, 0.0], [0.0, c, s], [0.0, -s, c]])


def dRx(g: float) -> np.ndarray:
    c, s = np.cos(g), np.sin(g)
    return np.array([[0.0, 0.0, 0.0], [0.0, -s, c], [0.0, -c, -s]])


# ------------------------------------------------------------------ quaternion algebra
def quat_multiply(p, q) -> np.ndarray:
    """Hamilton product p (x) q of two scalar-first quaternions (4,).

    Parameters
    ----------
    p, q : array_like, shape (4,)
        Quaternions [q0, q1, q2, q3], scalar first.

    Returns
    -------
    numpy.ndarray, shape (4,)
        p (x) q, with R(p (x) q) = R(p) R(q) (:func:`quat_to_dcm`).
    """
    p0, pv = p[0], np.asarray(p[1:], float)
    q0, qv = q[0], np.asarray(q[1:], float)
    return np.concatenate([[p0 * q0 - pv @ qv], p0 * qv + q0 * pv + np.cross(pv, qv)])


def quat_conjugate(q) -> np.ndarray:
    """Conjugate q* = [q0, -q_v] of scalar-first quaternions (..., 4): the inverse of a unit
    quaternion, R(q*) = R(q)^T."""
    q = np.asarray(q, float)
    return np.concatenate([q[..., :1], -q[..., 1:]], axis=-1)


def quat_rate(q, w) -> np.ndarray:
    """Quaternion kinematics q' = 1/2 q (x) [0, w] of the body rate w.

    Parameters
    ----------
    q : array_like, shape (4,)
        Attitude quaternion, scalar first.
    w : array_like, shape (3,)
        Body angular rate, body axes [rad/s].

    Returns
    -------
    numpy.ndarray, shape (4,)
        q', the same terms in the same order as the compiled right-hand side
        (``flexsc.spacecraft.fast.rhs_core``).
    """
    q0, q1, q2, q3 = q[0], q[1], q[2], q[3]
    return np.array([0.5 * (-q1 * w[0] - q2 * w[1] - q3 * w[2]), 0.5 * (q0 * w[0] + q2 * w[2] - q3 * w[1]),
                     0.5 * (q0 * w[1] + q3 * w[0] - q1 * w[2]), 0.5 * (q0 * w[2] + q1 * w[1] - q2 * w[0])])


def omega_matrix(w) -> np.ndarray:
    """Omega(w) of q' = 1/2 Omega(w) q for the body rate w (Eq 5.25), scalar-first q: the
    matrix of :func:`quat_rate`, linear in w."""
    wx, wy, wz = w
    return np.array([[0.0, -wx, -wy, -wz], [wx, 0.0, wz, -wy], [wy, -wz, 0.0, wx], [wz, wy, -wx, 0.0]])


def axis_quat(axis: int, angle: float) -> np.ndarray:
    """Quaternion of the rotation by ``angle`` [rad] about the body axis ``axis`` (0: x, 1: y,
    2: z), the R_x, R_y, R_z of the Euler sequences."""
    q = np.zeros(4)
    q[0] = np.cos(0.5 * angle)
    q[1 + axis] = np.sin(0.5 * angle)
    return q


def axis_angle_to_quat(axis, angle: float) -> np.ndarray:
    """Quaternion [cos(angle/2), e sin(angle/2)] of the rotation by ``angle`` [rad] about the
    unit axis ``e``."""
    return np.r_[np.cos(angle / 2), np.asarray(axis, float) * np.sin(angle / 2)]


def principal_angle(q, q_d) -> np.ndarray:
    """Principal rotation angle [rad, in [0, pi]] between q (..., 4) and the target q_d (4,)."""
    q = np.asarray(q, float)
    q = q / np.linalg.norm(q, axis=-1, keepdims=True)
    qd = np.asarray(q_d, float) / np.linalg.norm(q_d)
    c = np.abs(q @ qd)                    # scalar part of q_d^* (x) q, up to sign
    return 2.0 * np.arccos(np.clip(c, 0.0, 1.0))


# ------------------------------------------------------------------ DCM
def quat_to_dcm(q: np.ndarray) -> np.ndarray:
    """R(q): body -> inertial components, q = [q0, q1, q2, q3] scalar first (unit), (..., 4)."""
    q = np.asarray(q, float)
    q0, q1, q2, q3 = np.moveaxis(q, -1, 0)
    R = np.empty(q.shape[:-1] + (3, 3))
    R[..., 0, 0] = q0 * q0 + q1 * q1 - q2 * q2 - q3 * q3
    R[..., 0, 1] = 2 * (q1 * q2 - q0 * q3)
    R[..., 0, 2] = 2 * (q1 * q3 + q0 * q2)
    R[..., 1, 0] = 2 * (q1 * q2 + q0 * q3)
    R[..., 1, 1] = q0 * q0 - q1 * q1 + q2 * q2 - q3 * q3
    R[..., 1, 2] = 2 * (q2 * q3 - q0 * q1)
    R[..., 2, 0] = 2 * (q1 * q3 - q0 * q2)
    R[..., 2, 1] = 2 * (q2 * q3 + q0 * q1)
    R[..., 2, 2] = q0 * q0 - q1 * q1 - q2 * q2 + q3 * q3
    return R


def dcm_to_quat(R) -> np.ndarray:
    """Unit quaternion (scalar first, q0 >= 0) of rotation matrices R (..., 3, 3), the inverse of
    :func:`quat_to_dcm` (Shepperd's method: from the largest of 4 q_i^2)."""
    R = np.asarray(R, float)
    tr = R[..., 0, 0] + R[..., 1, 1] + R[..., 2, 2]
    P = np.empty(R.shape[:-2] + (4, 4))              # 4 q q^T from the entries of R
    P[..., 0, 0] = 1.0 + tr
    P[..., 1, 1] = 1.0 + 2.0 * R[..., 0, 0] - tr
    P[..., 2, 2] = 1.0 + 2.0 * R[..., 1, 1] - tr
    P[..., 3, 3] = 1.0 + 2.0 * R[..., 2, 2] - tr
    P[..., 0, 1] = P[..., 1, 0] = R[..., 2, 1] - R[..., 1, 2]
    P[..., 0, 2] = P[..., 2, 0] = R[..., 0, 2] - R[..., 2, 0]
    P[..., 0, 3] = P[..., 3, 0] = R[..., 1, 0] - R[..., 0, 1]
    P[..., 1, 2] = P[..., 2, 1] = R[..., 1, 0] + R[..., 0, 1]
    P[..., 1, 3] = P[..., 3, 1] = R[..., 0, 2] + R[..., 2, 0]
    P[..., 2, 3] = P[..., 3, 2] = R[..., 2, 1] + R[..., 1, 2]
    k = np.argmax(np.diagonal(P, axis1=-2, axis2=-1), axis=-1)[..., None, None]
    row = np.take_along_axis(P, np.broadcast_to(k, P.shape[:-2] + (1, 4)), axis=-2)[..., 0, :]   # 4 q_k q
    q = row / np.linalg.norm(row, axis=-1, keepdims=True)
    return np.where(q[..., :1] < 0.0, -q, q)


# ------------------------------------------------------------------ Euler angles
def euler321_to_quat(roll: float, pitch: float, yaw: float) -> np.ndarray:
    """q of R = R_z(yaw) R_y(pitch) R_x(roll) (3-2-1, body -> inertial; the inverse of
    :func:`dcm_to_euler321`), the product (q_z (x) q_y) (x) q_x."""
    return quat_multiply(quat_multiply(axis_quat(2, yaw), axis_quat(1, pitch)), axis_quat(0, roll))


def euler123_to_quat(a1: float, a2: float, a3: float) -> np.ndarray:
    """q of R = R_x(a1) R_y(a2) R_z(a3) (1-2-3 body sequence; the alternative reading of
    Table 6.2; the inverse of :func:`dcm_to_euler123`), the product (q_x (x) q_y) (x) q_z."""
    return quat_multiply(quat_multiply(axis_quat(0, a1), axis_quat(1, a2)), axis_quat(2, a3))


def dcm_to_euler321(R: np.ndarray) -> np.ndarray:
    """(roll, pitch, yaw) in rad of R = R_z(yaw) R_y(pitch) R_x(roll) (3-2-1, body -> inertial)."""
    roll = np.arctan2(R[..., 2, 1], R[..., 2, 2])
    pitch = -np.arcsin(np.clip(R[..., 2, 0], -1.0, 1.0))
    yaw = np.arctan2(R[..., 1, 0], R[..., 0, 0])
    return np.stack([roll, pitch, yaw], axis=-1)


def dcm_to_euler123(R: np.ndarray) -> np.ndarray:
    """(a1, a2, a3) in rad of R = R_x(a1) R_y(a2) R_z(a3) (1-2-3, body -> inertial)."""
    a1 = np.arctan2(-R[..., 1, 2], R[..., 2, 2])
    a2 = np.arcsin(np.clip(R[..., 0, 2], -1.0, 1.0))
    a3 = np.arctan2(-R[..., 0, 1], R[..., 0, 0])
    return np.stack([a1, a2, a3], axis=-1)


# ------------------------------------------------------------------ MRPs
def quat_to_mrp(q, short: bool = True) -> np.ndarray:
    """sigma = q_v / (1 + q0) of a scalar-first quaternion (..., 4); with ``short`` the sign of
    q is chosen with q0 >= 0, which gives |sigma| <= 1 (the short rotation)."""
    q = np.asarray(q, float)
    q = q / np.linalg.norm(q, axis=-1, keepdims=True)
    if short:
        q = np.where(q[..., :1] < 0.0, -q, q)
    return q[..., 1:] / (1.0 + q[..., :1])


def mrp_to_quat(sigma) -> np.ndarray:
    """Scalar-first unit quaternion of an MRP set: q0 = (1 - s^2)/(1 + s^2), q_v = 2 sigma/(1 + s^2)."""
    s = np.asarray(sigma, float)
    s2 = np.sum(s * s, axis=-1, keepdims=True)
    return np.concatenate([(1.0 - s2) / (1.0 + s2), 2.0 * s / (1.0 + s2)], axis=-1)


def mrp_to_dcm(sigma) -> np.ndarray:
    """R(sigma) = I + [8 [sigma x]^2 + 4 (1 - s^2) [sigma x]] / (1 + s^2)^2: body -> inertial
    components, the same matrix as quat_to_dcm(mrp_to_quat(sigma))."""
    s = np.asarray(sigma, float)
    s2 = s @ s
    S = skew(s)
    return np.eye(3) + (8.0 * S @ S + 4.0 * (1.0 - s2) * S) / (1.0 + s2) ** 2


def shadow(sigma) -> np.ndarray:
    """The shadow set -sigma / |sigma|^2 (same attitude)."""
    s = np.asarray(sigma, float)
    return -s / np.sum(s * s, axis=-1, keepdims=True)


def shadow_switch(sigma, threshold: float = 1.0) -> np.ndarray:
    """sigma, or its shadow where |sigma| > threshold (row-wise for (..., 3)): with the default
    threshold |sigma| <= 1, so integrated MRPs never reach the singularity at phi = +-360 deg."""
    s = np.asarray(sigma, float)
    n2 = np.sum(s * s, axis=-1, keepdims=True)
    return np.where(n2 > threshold ** 2, -s / np.where(n2 > 0, n2, 1.0), s)
