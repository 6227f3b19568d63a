"""Attitude kinematics of the spacecraft model: cross-product matrix, the wing rotation R_x
(book Eq 2.115), quaternion -> DCM and 3-2-1 Euler angles (plots only; attitude is integrated
as a quaternion)."""
from __future__ import annotations

import numpy as np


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

# ------------------------------------------------------------------ kinematics
def quat_to_dcm(q: np.ndarray) -> np.ndarray:
    """R(q): body -> inertial components, q = [q0, q1, q2, q3] scalar first (unit)."""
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

def dcm_to_euler321(R: np.ndarray) -> np.ndarray:
    """(roll, pitch, yaw) in rad of R = R_z(yaw) R_y(pitch) R_x(roll) (3-2-1, body -> inertial)."""
    roll = np.arctan2(R[..., 2, 1], R[..., 2, 2])
    pitch = -np.arcsin(np.clip(R[..., 2, 0], -1.0, 1.0))
    yaw = np.arctan2(R[..., 1, 0], R[..., 0, 0])
    return np.stack([roll, pitch, yaw], axis=-1)
