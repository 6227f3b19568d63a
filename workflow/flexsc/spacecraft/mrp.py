"""Differential kinematics of the modified Rodrigues parameters (MRPs) for the sliding-mode
attitude law of book 6.3.

The book's Sect. 6.3.1.1 (Eqs 6.23-6.33) is lost with pp. 146-153; this is the standard set
(Schaub & Junkins; Crassidis & Markley 1996) rebuilt in CH6_7_GUIDE section 2.1.  The MRP
itself, sigma = q_v / (1 + q0) = e tan(phi/4), its shadow set and its conversions to and from
quaternions and DCMs are in :mod:`.kinematics` with the package's attitude convention
(scalar-first Hamilton quaternions, R body -> inertial).  Here:

- Kinematics sigma' = G(sigma) omega, omega the body rate (body axes),
  G(sigma) = 1/4 [(1 - sigma^T sigma) I + 2 [sigma x] + 2 sigma sigma^T],
  G^-1(sigma) = 4 / (1 + sigma^T sigma)^2 [(1 - sigma^T sigma) I - 2 [sigma x] + 2 sigma sigma^T].
- Single axis: sigma = tan(theta/4), G = (1 + sigma^2)/4, G^-1 sigma = 2 sin(theta/2).
- The relative MRP of the 'composition' error of the law (:func:`mrp_relative`).
"""
from __future__ import annotations

import numpy as np

from .kinematics import mrp_to_quat, quat_conjugate, quat_multiply, quat_to_mrp, skew

__all__ = ["G", "G_inv", "G_inv_dot", "mrp_rate", "mrp_relative"]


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


def mrp_relative(sigma, sigma_d) -> np.ndarray:
    """MRP of the error rotation R_e = R(sigma_d)^T R(sigma) (body relative to the target
    frame), short rotation: the 'composition' error of the sliding law."""
    qe = quat_multiply(quat_conjugate(mrp_to_quat(sigma_d)), mrp_to_quat(sigma))
    return quat_to_mrp(qe)
