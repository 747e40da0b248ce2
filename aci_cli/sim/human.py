"""The simulated partner: a torso following the motion source, a dynamic hand pulled by an arm impedance.

Arm force on the hand (world frame), saturated to ``max_force_n`` in magnitude::

    F = K (x_int - x) + D (v_int - v) + F_load

with x_int, v_int the intended hand position and velocity and F_load the object load
the partner learned to hold while the grasp settled. The hand's own weight is carried
separately (it is not part of the effort). The same law, with its own gains and
``max_torque_nm``, holds the hand's orientation.

The script advances at a rate r in [0, 1]: r relaxes toward 0 while the hand lags its
intended pose by more than ``hand_lag_tolerance_m`` or the robot's grasp marker is out
of line (D_AM integrand) by more than ``object_lag_tolerance_m``, and back toward 1 once
both are below 60 % of their tolerance. A person waits for the robot: a robot that does
not follow makes the task slow, or never finished.
"""

from __future__ import annotations

import math

import numpy as np
import pybullet as pb

from ..config import HumanConfig
from .motion import Intention, MotionSource, yaw_matrix
from .objects import Hand

RATE_TIME_CONSTANT_S = 0.15  # how quickly a person stops or starts when the robot lags or catches up
RESUME_FRACTION = 0.6
GRAVITY = np.array([0.0, 0.0, -9.81])


def _rotation_log(R: np.ndarray) -> np.ndarray:
    """Axis-angle vector of a rotation matrix (scalar math: this runs at the physics rate)."""
    (r00, r01, r02), (r10, r11, r12), (r20, r21, r22) = R.tolist()
    cos = min(max((r00 + r11 + r22 - 1.0) / 2.0, -1.0), 1.0)
    angle = math.acos(cos)
    w = np.array([r21 - r12, r02 - r20, r10 - r01])
    if angle < 1e-6:
        return w / 2.0
    return w * angle / (2.0 * math.sin(angle))


def _saturate(vec: np.ndarray, limit: float) -> np.ndarray:
    n = math.sqrt(float(vec @ vec))
    return vec if n <= limit else vec * (limit / n)


class Partner:
    def __init__(self, cfg: HumanConfig, motion: MotionSource, hand: Hand):
        """``hand`` was built with the object, at ``motion.at(0).hand_pos``."""
        self.cfg, self.motion, self.hand = cfg, motion, hand
        self.tau, self.rate, self.stalled = 0.0, 0.0, False
        self.intention: Intention = motion.at(0.0)
        self.f_load = np.zeros(3)
        self.force = np.zeros(3)
        self._marker_offset0: np.ndarray | None = None
        self.motion_offset = np.zeros(3)  # where the hand settled, relative to the script's start
        self._x_int = self.intention.hand_pos.copy()
        self._v_int = np.zeros(3)
        self._R_int = yaw_matrix(self.intention.hand_yaw)

    # --- state ------------------------------------------------------------------------------

    def hand_state(self) -> tuple[np.ndarray, float, np.ndarray, np.ndarray]:
        """Hand position, yaw, linear and angular velocity (world)."""
        pos, orn, lin, ang = self.hand.state()
        return pos, pb.getEulerFromQuaternion(orn)[2], lin, ang

    def begin(self, robot_marker: np.ndarray, human_marker: np.ndarray, load: np.ndarray) -> None:
        """End of the grasp: hold from where the hand is, with the load it settled under."""
        self.f_load = np.asarray(load, float)
        self._marker_offset0 = robot_marker - human_marker
        pos, _, _, _ = self.hand_state()
        self.motion_offset = pos - self.intention.hand_pos
        self._x_int = pos

    def object_misalignment(self, robot_marker: np.ndarray, human_marker: np.ndarray) -> float:
        if self._marker_offset0 is None:
            return 0.0
        return float(np.linalg.norm(robot_marker - human_marker - self._marker_offset0))

    # --- the two loops ----------------------------------------------------------------------

    def advance(self, dt: float, robot_marker: np.ndarray, human_marker: np.ndarray) -> Intention:
        """Control-rate update of the script: decide to go on or wait, and advance tau."""
        pos, _, _, _ = self.hand_state()
        hand_lag = float(np.linalg.norm(self._x_int - pos))
        misaligned = self.object_misalignment(robot_marker, human_marker)
        h_tol, o_tol = self.cfg.hand_lag_tolerance_m, self.cfg.object_lag_tolerance_m
        if self.stalled:
            self.stalled = hand_lag > RESUME_FRACTION * h_tol or misaligned > RESUME_FRACTION * o_tol
        else:
            self.stalled = hand_lag > h_tol or misaligned > o_tol
        target = 0.0 if self.stalled else 1.0
        self.rate += (target - self.rate) * min(1.0, dt / RATE_TIME_CONSTANT_S)
        self.tau += self.rate * dt
        self.intention = self.motion.at(self.tau)
        self._x_int = self.intention.hand_pos + self.motion_offset
        self._v_int = self.rate * self.intention.hand_vel
        self._R_int = yaw_matrix(self.intention.hand_yaw)
        return self.intention

    def apply_forces(self) -> None:
        """Physics-rate: the arm impedance force and torque on the hand, plus its own weight carried."""
        arm = self.cfg.arm
        pos, orn, lin, ang = self.hand.state()
        force = (
            arm.stiffness_n_m * (self._x_int - pos) + arm.damping_n_s_m * (self._v_int - lin) + self.f_load
        )
        self.force = _saturate(force, arm.max_force_n)
        R = np.array(pb.getMatrixFromQuaternion(orn)).reshape(3, 3)
        torque = arm.rot_stiffness_nm_rad * _rotation_log(self._R_int @ R.T) - arm.rot_damping_nms_rad * ang
        self.hand.push(
            self.force - self.cfg.hand_mass_kg * GRAVITY, _saturate(torque, arm.max_torque_nm), pos
        )
