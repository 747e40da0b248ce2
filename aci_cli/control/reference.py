"""Reference generator: the zeta blend of translation and rotation twists, integrated into x_d (Eqs. 7-8)."""

from __future__ import annotations

import numpy as np
import numpy.typing as npt
import pinocchio as pin

_ORTHONORMAL_TOL = 1e-6
_REPROJECT_EVERY = 500  # steps between projections of x_d_rot back onto SO(3)
_ZERO3 = np.zeros(3)
_ZERO3.flags.writeable = False


def _project_to_so3(R: np.ndarray) -> np.ndarray:
    U, _, Vt = np.linalg.svd(R)
    if np.linalg.det(U @ Vt) < 0.0:
        U[:, -1] *= -1.0
    return U @ Vt


def _position(name: str, value: npt.ArrayLike) -> np.ndarray:
    p = np.asarray(value, dtype=float)
    if p.shape != (3,) or not np.isfinite(p).all():
        raise ValueError(f"{name} must be a finite vector of shape (3,) (x, y, z in m), got {p!r}")
    return p.copy()


def _rotation(name: str, value: npt.ArrayLike) -> np.ndarray:
    R = np.asarray(value, dtype=float)
    if R.shape != (3, 3) or not np.isfinite(R).all():
        raise ValueError(f"{name} must be a finite 3x3 rotation matrix (world from tool), got {R!r}")
    err = float(np.abs(R.T @ R - np.eye(3)).max())
    if err > _ORTHONORMAL_TOL or np.linalg.det(R) <= 0.0:
        raise ValueError(
            f"{name} must be a rotation matrix (R^T R = I within {_ORTHONORMAL_TOL}, det R = +1); "
            f"got max |R^T R - I| = {err:.3g}, det R = {np.linalg.det(R):.3g}"
        )
    return R.copy()


class ReferenceGenerator:
    r"""The pose and twist references sent to the whole-body controller.

    The twist reference blends the rotation plan and the translation unit with the rotation
    intention flag :math:`\zeta` (Eq. 7):

    .. math::

        \dot x_d = \zeta \, \dot x_{rot} + (1 - \zeta) \, \dot x_{trans},
        \qquad \dot x_{trans} = [v_{trans}^T, 0^T]^T ,

    and the pose reference is its integral from the start (Eq. 8),
    :math:`x_d(t_c) = \int_0^{t_c} \dot x_d \, dt`. A twist is ``[v, omega]``: linear then
    angular velocity, both in the world frame. Integration is exact for a twist held over the
    control period :math:`\Delta t`:

    .. math::

        p_{d,k+1} = p_{d,k} + \Delta t \, v_k, \qquad
        R_{d,k+1} = \exp([\Delta t \, \omega_k]_\times) \, R_{d,k}

    (world-frame angular velocity, so the exponential multiplies on the left).

    :meth:`step` returns :math:`x_d(t_k)`, the integral up to the current time, with the
    twist :math:`\dot x_d(t_k)` to be applied over :math:`[t_k, t_{k+1})`; that twist is then
    accumulated, so the next call returns :math:`x_d(t_{k+1})`. This is the pair the tracking
    law :math:`\dot x_d + K (x_d - x)` of Eq. 1 needs at :math:`t_k`.

    Args:
        x0_pos: Initial tool position [m], shape (3,), world frame.
        x0_rot: Initial tool orientation, a 3x3 rotation matrix (world from tool).
        dt: Control period :math:`\Delta t` [s].
    """

    def __init__(
        self, x0_pos: npt.ArrayLike, x0_rot: npt.ArrayLike, dt: float, *, check_inputs: bool = True
    ):
        """``check_inputs``: check each step's arguments (shapes, finite values, zeta in [0, 1]); a
        caller that produces them itself (the interface) turns it off."""
        if not (np.isfinite(dt) and dt > 0.0):
            raise ValueError(f"dt must be a positive, finite control period in seconds, got {dt!r}")
        self.dt = float(dt)
        self.check_inputs = bool(check_inputs)
        self.reset(x0_pos, x0_rot)

    def reset(self, pos: npt.ArrayLike, rot: npt.ArrayLike) -> None:
        """Restart the integral of Eq. 8 at the pose ``(pos, rot)``."""
        self.x_d_pos = _position("pos", pos)
        self.x_d_rot = _rotation("rot", rot)
        self._steps = 0

    def step(
        self,
        v_trans: npt.ArrayLike,
        zeta: float = 0.0,
        xdot_rot: npt.ArrayLike | None = None,
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        r"""One control step.

        Args:
            v_trans: Translational reference of Eq. 5 [m/s], shape (3,).
            zeta: Rotation intention :math:`\zeta \in [0, 1]` (Alg. 1 gives 0 or 1).
            xdot_rot: Twist of the rotation plan ``[v, omega]``, shape (6,); required when
                ``zeta > 0``, zero when omitted.

        Returns:
            ``(x_d_pos, x_d_rot, xdot_d)``: :math:`x_d(t_k)` as a position (3,) and a rotation
            matrix (3, 3), and the twist :math:`\dot x_d(t_k)` (6,): arrays the generator never
            modifies afterwards (it rebinds its state; the rotation stays one array while it holds).
        """
        if self.check_inputs:
            v_trans, zeta, xdot_rot = self._check(v_trans, zeta, xdot_rot)
        # Eq. 7; zeta is 0 or 1 from Alg. 1, where the blend is one of the two twists exactly.
        if zeta == 0.0:
            xdot_d = np.concatenate([v_trans, _ZERO3])
        elif zeta == 1.0:
            xdot_d = np.array(xdot_rot, dtype=float)
        else:
            xdot_trans = np.concatenate([v_trans, _ZERO3])
            xdot_d = zeta * np.asarray(xdot_rot, dtype=float) + (1.0 - zeta) * xdot_trans

        x_d_pos, x_d_rot = self.x_d_pos, self.x_d_rot
        # Eq. 8, exact for the twist held over the period (new arrays: the returned ones stay as they are).
        self.x_d_pos = x_d_pos + self.dt * xdot_d[:3]
        omega = xdot_d[3:]
        if zeta != 0.0 and omega.any():  # zeta = 0: omega is zero (Eq. 7), the rotation stays
            self.x_d_rot = pin.exp3(self.dt * omega).dot(x_d_rot)
        self._steps += 1
        if self._steps % _REPROJECT_EVERY == 0:
            self.x_d_rot = _project_to_so3(self.x_d_rot)
        return x_d_pos, x_d_rot, xdot_d

    @staticmethod
    def _check(v_trans, zeta, xdot_rot) -> tuple[np.ndarray, float, np.ndarray | None]:
        v_trans = np.asarray(v_trans, dtype=float)
        if v_trans.shape != (3,) or not np.isfinite(v_trans).all():
            raise ValueError(f"v_trans must be a finite vector of shape (3,) in m/s, got {v_trans!r}")
        zeta = float(zeta)
        if not 0.0 <= zeta <= 1.0:
            raise ValueError(f"zeta must be in [0, 1] (0: translate, 1: rotate), got {zeta}")
        if xdot_rot is None:
            if zeta > 0.0:
                raise ValueError(f"zeta = {zeta} > 0 needs the rotation twist xdot_rot (shape (6,))")
            return v_trans, zeta, None
        xdot_rot = np.asarray(xdot_rot, dtype=float)
        if xdot_rot.shape != (6,) or not np.isfinite(xdot_rot).all():
            raise ValueError(f"xdot_rot must be a finite twist [v, omega] of shape (6,), got {xdot_rot!r}")
        return v_trans, zeta, xdot_rot
