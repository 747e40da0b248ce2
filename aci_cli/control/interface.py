"""Adaptive Collaborative Interface (Fig. 2, translation only): force and hand velocity to x_d, xdot_d."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import numpy.typing as npt

from ..config import ControllerConfig
from .admittance import Admittance
from .reference import ReferenceGenerator
from .translation import ObjectTranslation


def _frozen(a: np.ndarray) -> np.ndarray:
    a = np.array(a, dtype=float)  # own copy
    a.flags.writeable = False
    return a


@dataclass(frozen=True)
class InterfaceOutput:
    """What one step of the interface produces (world frame, SI; arrays are read-only copies).

    Attributes:
        alpha: Adaptive index of Eq. 4, in [0, 1].
        zeta: Rotation intention (always 0 until the Object Rotation unit is wired in).
        v_adm: Admittance velocity of Eq. 3 [m/s], shape (3,).
        v_trans: Translational reference of Eq. 5 [m/s], shape (3,).
        x_d_pos: Reference position of Eq. 8 at the current time [m], shape (3,).
        x_d_rot: Reference orientation of Eq. 8, rotation matrix (3, 3), world from tool.
        xdot_d: Reference twist of Eq. 7 ``[v, omega]``, shape (6,).
    """

    alpha: float
    zeta: float
    v_adm: np.ndarray
    v_trans: np.ndarray
    x_d_pos: np.ndarray
    x_d_rot: np.ndarray
    xdot_d: np.ndarray


class CollaborativeInterface:
    r"""Admittance (Eq. 3) -> Object Translation (Eqs. 4-5) -> Reference Generator (Eqs. 7-8).

    Called once per control step with the filtered F/T force :math:`F_H` and the MoCap hand
    velocity :math:`v_h`; its :math:`x_d, \dot x_d` go to the whole-body controller. The
    controller kind picks the translation law: ``"aci"`` (Eqs. 4-5), ``"admittance"``
    (:math:`v_{trans} = v_{adm}`) or ``"teleop"`` (:math:`v_{trans} = v_h`). The Object
    Rotation unit is not wired in yet, so :math:`\zeta = 0`.

    Args:
        controller: The scenario's controller block (kind, admittance and translation gains).
        dt: Control period [s].
        x0_pos: Tool position at the start [m], shape (3,).
        x0_rot: Tool orientation at the start, 3x3 rotation matrix (world from tool).
    """

    def __init__(
        self,
        controller: ControllerConfig,
        dt: float,
        x0_pos: npt.ArrayLike,
        x0_rot: npt.ArrayLike,
    ):
        self.controller = controller
        self.dt = float(dt)
        self.admittance = Admittance(controller.admittance, dt)
        self.translation = ObjectTranslation(controller.translation, dt, mode=controller.kind)
        self.reference = ReferenceGenerator(x0_pos, x0_rot, dt)

    def reset(self, x0_pos: npt.ArrayLike, x0_rot: npt.ArrayLike) -> None:
        """Back to rest at the pose ``(x0_pos, x0_rot)`` (for example after the grasp is tared)."""
        self.admittance.reset()
        self.translation.reset()
        self.reference.reset(x0_pos, x0_rot)

    def step(self, force: npt.ArrayLike, v_h: npt.ArrayLike) -> InterfaceOutput:
        """One control step.

        Args:
            force: Filtered, tared F/T force [N], shape (3,), world frame: the force the partner
                applies on the robot through the object (a push along +x gives +f_x, and the
                admittance moves the robot along +x).
            v_h: Partner's hand velocity from the MoCap [m/s], shape (3,), world frame.
        """
        v_adm = self.admittance.step(force)
        v_trans, alpha = self.translation.step(v_adm, v_h)
        zeta = 0.0
        x_d_pos, x_d_rot, xdot_d = self.reference.step(v_trans, zeta)
        return InterfaceOutput(
            alpha=float(alpha),
            zeta=zeta,
            v_adm=_frozen(v_adm),
            v_trans=_frozen(v_trans),
            x_d_pos=_frozen(x_d_pos),
            x_d_rot=_frozen(x_d_rot),
            xdot_d=_frozen(xdot_d),
        )
