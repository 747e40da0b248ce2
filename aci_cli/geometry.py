"""Rotations and poses shared by the controller and the simulation: yaws about z, SO(3) via pinocchio.

Neutral ground: numpy and pinocchio only, so both ``control`` (which must not import the
simulator) and ``sim`` use the same helpers.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np
import numpy.typing as npt
import pinocchio as pin

_E_Z = np.array([0.0, 0.0, 1.0])


def wrap_angle(angle: float) -> float:
    """``angle`` wrapped to (-pi, pi]."""
    return float(math.atan2(math.sin(angle), math.cos(angle)))


def yaw_matrix(yaw: float) -> np.ndarray:
    r""":math:`R_z(\psi)`, the rotation about the world z axis by ``yaw``."""
    c, s = math.cos(yaw), math.sin(yaw)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def yaw_of(R: npt.ArrayLike) -> float:
    """Yaw of a rotation matrix about the world z axis, ``atan2(R[1, 0], R[0, 0])`` (exact for a pure yaw)."""
    R = np.asarray(R, dtype=float)
    return float(math.atan2(R[1, 0], R[0, 0]))


def pose_matrix(pos: npt.ArrayLike, rot: npt.ArrayLike) -> np.ndarray:
    """The 4x4 homogeneous transform of a position (3,) and a rotation matrix (3, 3)."""
    T = np.eye(4)
    T[:3, :3] = np.asarray(rot, dtype=float)
    T[:3, 3] = np.asarray(pos, dtype=float)
    return T


def rotation_vector(rotation: Sequence[float] | Sequence[Sequence[float]] | np.ndarray) -> np.ndarray:
    r""":math:`\log_3`: the axis-angle vector (angle in [0, pi]) of a rotation matrix (3, 3) or of a
    unit quaternion given as (x, y, z, w), PyBullet's order (pinocchio's ``log3``)."""
    if len(rotation) == 4:
        # From its four floats: no array is built (the bag's springs call this at the physics rate).
        x, y, z, w = rotation
        return pin.log3(pin.Quaternion(float(w), float(x), float(y), float(z)))
    return pin.log3(np.asarray(rotation, dtype=float))


def quat_z_to(direction: npt.ArrayLike) -> tuple[float, float, float, float]:
    """The shortest rotation taking +z onto ``direction``, as (x, y, z, w) (capsules lie along z)."""
    d = np.asarray(direction, dtype=float)
    q = pin.Quaternion.FromTwoVectors(_E_Z, d / np.linalg.norm(d))
    return tuple(float(c) for c in q.coeffs())
