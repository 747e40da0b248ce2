"""The safety monitors of the loop: the base's limits and the protective stop with its brakes (what a real
Kairos does), and the sanity monitor that ends a run whose simulation is no longer believable."""

from __future__ import annotations

import itertools
import math
from collections.abc import Callable

import numpy as np

from ..config import SafetyConfig, SanityConfig

FAR_AWAY_M = 50.0  # a body this far from the origin has flown off
HAND_EXPLODED_MPS = 20.0  # a partner's hand this fast has exploded


class SimulationError(RuntimeError):
    """The simulation itself went wrong (NaN, a body flying off, a state beyond the sanity bounds).

    ``what`` names the check (``nan``, ``flew_off``, ``hand_exploded``, ``tool_speed``, ``ft_force``,
    ``acceleration``) and ``t`` the simulated time [s].
    """

    def __init__(self, t: float, what: str, message: str):
        self.t, self.what = float(t), what
        super().__init__(f"t={t:.3f} s: {message}")


def limit_base(qdot: np.ndarray, base_speed: float, yaw_rate: float) -> np.ndarray:
    """The base's planar speed and yaw rate limits, in place on ``qdot`` (base x, y, yaw first)."""
    speed = math.hypot(qdot[0], qdot[1])
    if speed > base_speed:
        qdot[:2] *= base_speed / speed
    qdot[2] = min(max(qdot[2], -yaw_rate), yaw_rate)
    return qdot


class SafetyMonitor:
    """Between the whole-body controller and the robot: base limits, and a protective stop on the wrist force.

    A stop starts when the force magnitude passes ``max_wrist_force_n`` and ends once it has stayed
    below ``resume_force_fraction`` of it for ``resume_hold_s``; while it holds, ``stopped`` is
    true, the joints are commanded zero velocity and the loop engages the robot's brakes
    (``SimRobot.brake``), as a real arm's protective stop does. Each start and end is an event.
    The force is the one the robot's joints feel (the true force on the tool), not the F/T
    sensor's reading: a fault of the sensor does not trip the stop.
    """

    def __init__(self, cfg: SafetyConfig, dt: float, event: Callable[..., None]):
        """``event(t, kind, **fields)`` records an event (``EventTracker.add``)."""
        self.cfg, self.dt, self._event = cfg, float(dt), event
        self.stopped = False
        self._calm_s = 0.0

    def step(self, t: float, qdot: np.ndarray, force_n: float) -> np.ndarray:
        """The joint velocities the robot may execute this step, given the WBC's and the wrist force [N]."""
        cfg = self.cfg
        limit = cfg.max_wrist_force_n
        if not self.stopped and force_n > limit:
            self.stopped, self._calm_s = True, 0.0
            self._event(t, "protective_stop", force_n=force_n)
        elif self.stopped:
            self._calm_s = self._calm_s + self.dt if force_n < cfg.resume_force_fraction * limit else 0.0
            if self._calm_s >= cfg.resume_hold_s:
                self.stopped = False
                self._event(t, "protective_stop_end")
        if self.stopped:
            return np.zeros_like(qdot)
        return limit_base(qdot, cfg.base_speed_mps, cfg.base_yaw_rate_rad_s)


def check_believable(t: float, q: np.ndarray, qd: np.ndarray, hand: np.ndarray, hand_v: np.ndarray,
                     bodies: np.ndarray) -> None:
    """Raise SimulationError when a state is not finite or a body has flown off or exploded."""
    for name, value in (
        ("robot joint positions", q),
        ("robot joint velocities", qd),
        ("hand", hand),
        ("object", bodies),
    ):
        if not np.isfinite(value).all():
            raise SimulationError(t, "nan", f"{name} became NaN or infinite")
    if np.max(np.abs(bodies)) > FAR_AWAY_M or np.max(np.abs(hand)) > FAR_AWAY_M:
        raise SimulationError(t, "flew_off", f"a body flew off (more than {FAR_AWAY_M} m from the origin)")
    speed = float(np.linalg.norm(hand_v))
    if speed > HAND_EXPLODED_MPS:
        raise SimulationError(t, "hand_exploded", f"the partner's hand exploded (speed {speed:.1f} m/s)")


def fastest_tool_speed(J_lin: np.ndarray, qdot_max: np.ndarray) -> float:
    r"""The fastest the tool can move with every joint within its velocity limit:
    :math:`\max_{|\dot q_i| \le \dot q_{max,i}} \|J_v \dot q\|`.

    A convex function's maximum over a box is at a vertex, so it is taken over the :math:`2^n`
    sign patterns (512 for the Kairos' nine joints; one matrix product).
    """
    n = len(qdot_max)
    signs = _SIGNS.get(n)
    if signs is None:
        signs = _SIGNS[n] = np.array(list(itertools.product((-1.0, 1.0), repeat=n))).T
    v = (np.asarray(J_lin) * np.asarray(qdot_max)) @ signs
    return float(np.sqrt(np.max(np.einsum("ij,ij->j", v, v))))


_SIGNS: dict[int, np.ndarray] = {}


class SanityMonitor:
    """The bounds beyond which a state is not physics a reader would accept (``safety.sanity``).

    :meth:`check`, called every ``every_s`` of simulated time, raises SimulationError (which
    ends the run as a failure: exit 1, ``failure.json``, no ``metrics.json``) when

    - ``tool_speed``: the tool moves faster than ``tool_speed_margin`` times the fastest the joint
      velocity limits allow at the configuration (:func:`fastest_tool_speed`): the joints were
      driven by something stronger than their servos;
    - ``ft_force``: the force between tool and object passes ``max_ft_force_n``;
    - ``acceleration``: the tool, the partner's hand or a body of the object changed its velocity
      since the last check by more than ``max_acceleration_mps2`` times the interval (the object's
      bodies' velocities are their displacements between checks: positions are read for the NaN
      check anyway, and a rope's 26 velocity reads would double the check's cost).

    The tool-speed bound is taken at a vertex of the joint-velocity box only when the tool is faster
    than ``tool_speed_margin`` times the fastest any one joint alone can move it (a lower bound of
    the vertex's; a co-carry's tool never is).

    Args:
        cfg: ``safety.sanity``.
        qdot_max: Joint velocity limits, in the joint order [rad/s or m/s].
        every_s: Simulated time between checks [s].
    """

    def __init__(self, cfg: SanityConfig, qdot_max: np.ndarray, every_s: float):
        self.cfg, self.qdot_max, self.every_s = cfg, np.asarray(qdot_max, dtype=float), float(every_s)
        self._last: np.ndarray | None = None  # the velocities of the last check, stacked (tool, hand, bodies)
        self._last_pos: np.ndarray | None = None  # the object's body positions at the last check

    def check(self, t: float, v_tool: np.ndarray, J_lin: np.ndarray, force: np.ndarray, hand_v: np.ndarray,
              body_pos: np.ndarray) -> None:
        """Raise SimulationError when a bound is passed (see the class docstring)."""
        cfg = self.cfg
        force_n = math.sqrt(force.dot(force))
        if force_n > cfg.max_ft_force_n:
            raise SimulationError(
                t, "ft_force", f"the force between tool and object reached {force_n:.0f} N, beyond any "
                f"limit (safety.sanity.max_ft_force_n = {cfg.max_ft_force_n:g} N)")
        speed = math.sqrt(v_tool.dot(v_tool))
        one_joint = float(np.max(np.linalg.norm(J_lin, axis=0) * self.qdot_max))
        if speed > cfg.tool_speed_margin * one_joint and speed > cfg.tool_speed_margin * (
            allowed := fastest_tool_speed(J_lin, self.qdot_max)
        ):
            raise SimulationError(
                t, "tool_speed", f"the tool moved at {speed:.2f} m/s, faster than its joint velocity "
                f"limits allow here ({allowed:.2f} m/s; safety.sanity.tool_speed_margin = "
                f"{cfg.tool_speed_margin:g})")
        body_pos = np.asarray(body_pos, dtype=float).reshape(-1, 3)
        last_pos, self._last_pos = self._last_pos, body_pos
        if last_pos is None or last_pos.shape != body_pos.shape:
            return
        velocities = np.vstack([v_tool, hand_v, (body_pos - last_pos) / self.every_s])
        if self._last is not None:
            dv = np.linalg.norm(velocities - self._last, axis=1)
            worst = int(np.argmax(dv))
            accel = float(dv[worst]) / self.every_s
            if accel > cfg.max_acceleration_mps2:
                name = ("the tool", "the partner's hand")[worst] if worst < 2 else f"object body {worst - 2}"
                raise SimulationError(t, "acceleration", f"{name} accelerated at {accel:.0f} m/s^2, beyond "
                                      f"physical bounds (safety.sanity.max_acceleration_mps2 = "
                                      f"{cfg.max_acceleration_mps2:g} m/s^2)")
        self._last = velocities
