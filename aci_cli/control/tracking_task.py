"""The tracking term of Eq. 1 as a mink task: follow a desired tool twist with pose feedback."""

from __future__ import annotations

import mujoco
import numpy as np
import numpy.typing as npt
import pinocchio as pin
from mink import Configuration, Task
from mink.exceptions import InvalidTarget, TargetNotSet, TaskDefinitionError
from mink.tasks import Objective


class TwistTrackingTask(Task):
    r"""Track a reference pose and twist of one body with a first-order pose feedback.

    This is the first term of the paper's Eq. 1,

    .. math::

        \| \dot x_d + K (x_d \ominus x) - J \dot q \|^2_{W_1},
        \qquad x_d \ominus x = \begin{bmatrix} p_d - p \\ \log_3(R_d R^T) \end{bmatrix},

    where :math:`J \in \mathbb{R}^{6 \times n_v}` is the world-aligned Jacobian of the body
    frame origin (linear rows first, then angular, both in world axes, as ``mj_jacBody``
    returns it) and :math:`\dot x_d = (v_d, \omega_d)` is the reference twist in the same
    convention. mink's decision variable is the displacement :math:`\Delta q = dt\,\dot q`, so
    the task residual is

    .. math::

        r(\Delta q) = J \Delta q - dt\,(\dot x_d + K (x_d \ominus x)) = J \Delta q + e,

    i.e. the task error is :math:`e = -dt\,(\dot x_d + K (x_d \ominus x))` with gain 1, and the
    cost vector is :math:`\sqrt{\mathrm{diag}(W_1)}` (mink squares it).

    Attributes:
        body_name: The MuJoCo body whose frame origin is tracked.
        K: Pose feedback gains, shape (6,), in [1/s].
        dt: Control period in [s] that turns velocities into displacements.
        last_pose_error: :math:`x_d \ominus x` as the last :meth:`compute_error` (or
            :meth:`pose_error`) found it, shape (6,); overwritten by the next call.
    """

    def __init__(
        self,
        model: mujoco.MjModel,
        body_name: str,
        K: npt.ArrayLike,
        cost: npt.ArrayLike,
        dt: float,
    ):
        """Constructor.

        Args:
            model: MuJoCo model of the robot.
            body_name: Name of the tracked body (its frame origin, not its centre of mass).
            K: Six non-negative feedback gains, [linear x, y, z, angular x, y, z].
            cost: Six non-negative costs, the square roots of diag(W1).
            dt: Control period in [s], > 0.
        """
        K = np.asarray(K, dtype=float)
        cost = np.asarray(cost, dtype=float)
        if K.shape != (6,) or not np.isfinite(K).all() or np.any(K < 0.0):
            raise TaskDefinitionError(f"{self.__class__.__name__} K must be six finite gains >= 0, got {K!r}")
        if cost.shape != (6,) or not np.isfinite(cost).all() or np.any(cost < 0.0):
            raise TaskDefinitionError(
                f"{self.__class__.__name__} cost must be six finite values >= 0, got {cost!r}"
            )
        if not (np.isfinite(dt) and dt > 0.0):
            raise TaskDefinitionError(f"{self.__class__.__name__} dt must be > 0 [s], got {dt!r}")
        body_id = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, body_name)
        if body_id == -1:
            names = [model.body(i).name for i in range(model.nbody)]
            raise TaskDefinitionError(
                f"{self.__class__.__name__}: body '{body_name}' is not in the model; bodies: {names}"
            )
        super().__init__(cost=cost, gain=1.0, lm_damping=0.0)
        self.body_name = body_name
        self.K = K
        self.dt = float(dt)
        self.body_id = body_id
        self._jac = np.zeros((6, model.nv))
        self._cost_column = cost[:, None]
        self.weighted_jacobian = np.zeros((6, model.nv))
        self.last_pose_error = np.zeros(6)
        self._pos_d: np.ndarray | None = None
        self._rot_d: np.ndarray | None = None
        self._twist_d: np.ndarray | None = None

    def set_reference(self, pos: np.ndarray, rot: np.ndarray, twist: np.ndarray, check: bool = True) -> None:
        """Set the reference pose and feed-forward twist, all in the world frame.

        Args:
            pos: Desired position p_d, shape (3,), [m].
            rot: Desired rotation matrix R_d, shape (3, 3).
            twist: Desired twist [v_d, omega_d], shape (6,), [m/s, rad/s].
            check: Check shapes and finite values (a caller that checked them turns it off).
        """
        if check:
            pos = np.asarray(pos, dtype=float)
            rot = np.asarray(rot, dtype=float)
            twist = np.asarray(twist, dtype=float)
            if pos.shape != (3,) or rot.shape != (3, 3) or twist.shape != (6,):
                raise InvalidTarget(
                    "reference must be pos (3,), rot (3, 3), twist (6,); got "
                    f"{pos.shape}, {rot.shape}, {twist.shape}"
                )
            if not (np.isfinite(pos).all() and np.isfinite(rot).all() and np.isfinite(twist).all()):
                raise InvalidTarget("reference contains NaN or inf")
        self._pos_d, self._rot_d, self._twist_d = pos, rot, twist

    def pose_error(self, configuration: Configuration) -> np.ndarray:
        r"""The pose error :math:`x_d \ominus x = [p_d - p, \log_3(R_d R^T)]` (world frame)."""
        if self._pos_d is None or self._rot_d is None:
            raise TargetNotSet(self.__class__.__name__)
        data = configuration.data
        rot = data.xmat[self.body_id].reshape(3, 3)
        e = self.last_pose_error
        np.subtract(self._pos_d, data.xpos[self.body_id], out=e[:3])
        e[3:] = pin.log3(self._rot_d.dot(rot.T))
        return e

    def compute_error(self, configuration: Configuration) -> np.ndarray:
        r"""Task error :math:`e = -dt\,(\dot x_d + K (x_d \ominus x))`, shape (6,)."""
        if self._twist_d is None:
            raise TargetNotSet(self.__class__.__name__)
        return -self.dt * (self._twist_d + self.K * self.pose_error(configuration))

    def compute_jacobian(self, configuration: Configuration) -> np.ndarray:
        r"""World-aligned body-origin Jacobian :math:`J`, shape (6, n_v), [linear; angular].

        Returns an internal buffer that the next call overwrites.
        """
        jac = self._jac
        mujoco.mj_jacBody(configuration.model, configuration.data, jac[:3], jac[3:], self.body_id)
        return jac

    def compute_qp_objective(self, configuration: Configuration) -> Objective:
        r"""The task's QP objective :math:`(H, c)`, :math:`H = (\sqrt{W_1} J)^T \sqrt{W_1} J`,
        :math:`c = (\sqrt{W_1} e)^T \sqrt{W_1} J` (mink's ``Task`` arithmetic, without its allocations).

        The weighted Jacobian :math:`\sqrt{W_1} J` is kept in :attr:`weighted_jacobian` (an internal
        buffer that the next call overwrites): the whole-body controller projects its posture task
        into its null space.
        """
        error = self.compute_error(configuration)
        jac = np.multiply(self._cost_column, self.compute_jacobian(configuration), out=self.weighted_jacobian)
        weighted_error = self.cost * (-self.gain * error)
        return Objective(jac.T.dot(jac), -weighted_error.dot(jac))

    def compute_qp_residual(self, configuration: Configuration) -> None:
        """None: mink adds :meth:`compute_qp_objective` to its damping as it is. (Its path for a residual
        stacks the tasks' residuals and multiplies them out again: for one task, a copy and three more
        numpy calls a step.)"""
        return None
