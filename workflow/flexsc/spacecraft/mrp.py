"""Modified Rodrigues parameters (MRPs) for the sliding-mode attitude law of book 6.3.

The book's Sect. 6.3.1.1 (Eqs 6.23-6.33) is lost with pp. 146-153; this is the standard set
(Schaub & Junkins; Crassidis & Markley 1996) rebuilt in CH6_7_GUIDE section 2.1:

- sigma = e tan(phi/4) for a rotation by phi about the unit axis e; from the project's
  scalar-first unit quaternion q = [q0, q1, q2, q3] (``kinematics.quat_to_dcm``: R(q) maps
  body to inertial components), sigma = q_v / (1 + q0).
- Shadow set sigma_s = -sigma / |sigma|^2 (the same attitude, phi -> phi - 2 pi sign(phi));
  :func:`shadow_switch` keeps |sigma| <= 1, so the parameters never pass the singularity at
  phi = +-360 deg.
- Kinematics sigma' = G(sigma) omega, omega the body rate (body axes),
  G(sigma) = 1/4 [(1 - sigma^T sigma) I + 2 [sigma x] + 2 sigma sigma^T],
  G^-1(sigma) = 4 / (1 + sigma^T sigma)^2 [(1 - sigma^T sigma) I - 2 [sigma x] + 2 sigma sigma^T].
- Single axis: sigma = tan(theta/4), G = (1 + sigma^2)/4, G^-1 sigma = 2 sin(theta/2).
- R(sigma) = I + [8 [sigma x]^2 + 4 (1 - sigma^T sigma) [sigma x]] / (1 + sigma^T sigma)^2,
  the same body -> inertial matrix as ``quat_to_dcm``.
"""
from __future__ import annotations

import numpy as np

from .kinematics import skew

__all__ = ["quat_to_mrp", "mrp_to_quat", "shadow", "shadow_switch", "G", "G_inv", "G_inv_dot",
           "mrp_rate", "mrp_to_dcm", "quat_multiply", "quat_conjugate", "mrp_relative",
           "principal_angle", "euler321_to_quat", "euler123_to_quat"]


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


def shadow(sigma) -> np.ndarray:
    """The shadow set -sigma / |sigma|^2 (same attitude)."""
    s = np.asarray(sigma, float)
    return -s / np.sum(s * s, axis=-1, keepdims=True)


def shadow_switch(sigma, threshold: float = 1.0) -> np.ndarray:
    """sigma, or its shadow where |sigma| > threshold (row-wise for (..., 3))."""
    s = np.asarray(sigma, float)
    n2 = np.sum(s * s, axis=-1, keepdims=True)
    return np.where(n2 > threshold ** 2, -s / np.where(n2 > 0, n2, 1.0), s)


def G(sigma) -> np.ndarray:
    """G(sigma) of sigma' = G(sigma) omega."""
    s = np.asarray(sigma, float)
    s2 = s @ s
    return 0.25 * ((1.0 - s2) * np.eye(3) + 2.0 * skew(s) + 2.0 * np.outer(s, s))


def G_inv(sigma) -> np.ndarray:
    """G(sigma)^-1 in closed form (exists for every finite sigma)."""
    s = np.asarray(sigma, float)
    s2 = s @ s
    return 4.0 / (1.0 + s2) ** 2 * ((1.0 - s2) * np.eye(3) - 2.0 * skew(s) + 2.0 * np.outer(s, s))


def G_inv_dot(sigma, sigma_dot) -> np.ndarray:
    """d/dt G^-1(sigma) along sigma' (the [d/dt G^-1(sigma)] term of Eq 6.53)."""
    s = np.asarray(sigma, float)
    sd = np.asarray(sigma_dot, float)
    s2 = s @ s
    a_dot = 2.0 * (s @ sd)
    c = 4.0 / (1.0 + s2) ** 2
    c_dot = -8.0 * a_dot / (1.0 + s2) ** 3
    M = (1.0 - s2) * np.eye(3) - 2.0 * skew(s) + 2.0 * np.outer(s, s)
    M_dot = -a_dot * np.eye(3) - 2.0 * skew(sd) + 2.0 * (np.outer(sd, s) + np.outer(s, sd))
    return c_dot * M + c * M_dot


def mrp_rate(sigma, omega) -> np.ndarray:
    """sigma' = G(sigma) omega (omega: body rate, body axes)."""
    return G(sigma) @ np.asarray(omega, float)


def mrp_to_dcm(sigma) -> np.ndarray:
    """R(sigma): body -> inertial components (the same matrix as quat_to_dcm(mrp_to_quat(sigma)))."""
    s = np.asarray(sigma, float)
    s2 = s @ s
    S = skew(s)
    return np.eye(3) + (8.0 * S @ S + 4.0 * (1.0 - s2) * S) / (1.0 + s2) ** 2


# ------------------------------------------------------------------ quaternion helpers
def quat_multiply(p, q) -> np.ndarray:
    """Hamilton product p (x) q of scalar-first quaternions: R(p (x) q) = R(p) R(q)."""
    p0, pv = p[0], np.asarray(p[1:], float)
    q0, qv = q[0], np.asarray(q[1:], float)
    return np.concatenate([[p0 * q0 - pv @ qv], p0 * qv + q0 * pv + np.cross(pv, qv)])


def quat_conjugate(q) -> np.ndarray:
    q = np.asarray(q, float)
    return np.concatenate([q[..., :1], -q[..., 1:]], axis=-1)


def mrp_relative(sigma, sigma_d) -> np.ndarray:
    """MRP of the error rotation R_e = R(sigma_d)^T R(sigma) (body relative to the target
    frame), short rotation: the 'composition' error of the sliding law."""
    qe = quat_multiply(quat_conjugate(mrp_to_quat(sigma_d)), mrp_to_quat(sigma))
    return quat_to_mrp(qe)


def principal_angle(q, q_d) -> np.ndarray:
    """Principal rotation angle (rad, in [0, pi]) between q (..., 4) and the target q_d (4,)."""
    q = np.asarray(q, float)
    q = q / np.linalg.norm(q, axis=-1, keepdims=True)
    qd = np.asarray(q_d, float) / np.linalg.norm(q_d)
    c = np.abs(q @ qd)                    # scalar part of q_d^* (x) q, up to sign
    return 2.0 * np.arccos(np.clip(c, 0.0, 1.0))


def _axis_quat(axis: int, angle: float) -> np.ndarray:
    q = np.zeros(4)
    q[0] = np.cos(0.5 * angle)
    q[1 + axis] = np.sin(0.5 * angle)
    return q


def euler321_to_quat(roll: float, pitch: float, yaw: float) -> np.ndarray:
    """q of R = R_z(yaw) R_y(pitch) R_x(roll) (3-2-1, body -> inertial; the inverse of
    ``kinematics.dcm_to_euler321``)."""
    return quat_multiply(quat_multiply(_axis_quat(2, yaw), _axis_quat(1, pitch)), _axis_quat(0, roll))


def euler123_to_quat(a1: float, a2: float, a3: float) -> np.ndarray:
    """q of R = R_x(a1) R_y(a2) R_z(a3) (1-2-3 body sequence; the alternative reading of Table 6.2)."""
    return quat_multiply(quat_multiply(_axis_quat(0, a1), _axis_quat(1, a2)), _axis_quat(2, a3))
