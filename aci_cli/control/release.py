r"""Partner-release detector: whether the partner has let go of the object, from what the robot senses.

Two signs, either held for ``hold_s`` (``controller.release``):

- ``distance``: the MoCap hand's distance :math:`d` from the robot's grasp (the tool, from the
  encoders) leaves what the object allows. At the first usable sample the detector takes the
  start's distance :math:`d_0`; the object lets the grasps come closer by :math:`c` and go farther
  apart by :math:`e` (``ObjectModel.grasp_travel_m``: a rigid rod neither, a slack rope all the way
  in and its slack out, an elastic sleeve its stretch under the partner's largest force), so a
  hand with :math:`d < d_0 - c - \delta` or :math:`d > d_0 + e + \delta`
  (:math:`\delta` = ``distance_margin_m``) is not holding it. Only fresh MoCap samples count.
- ``weight``: the F/T carries the whole object. The sensor was tared at the grasp, when the robot
  held its share :math:`W_r` (the tare, :math:`-f_{tare,z}`) of the object's weight :math:`W`; the
  partner held :math:`W_h = W - W_r`. The untared force is the reading plus the tare (turned with the
  sensor); when it is within ``weight_tolerance`` :math:`W_h` of :math:`(0, 0, -W)`, the partner
  carries nothing. Checked only where the partner's share at the grasp was at least
  ``min_partner_share_n`` (a slack rope's few grams, or a rod the robot holds as a cantilever, would
  make it a test of noise).

The first detection emits ``partner_released`` (with the ``reason`` and the distance or force);
the detector then stays released: the interface brings the robot to rest and holds it there.
"""

from __future__ import annotations

import math
from collections.abc import Callable

import numpy as np
import numpy.typing as npt

from ..config import ReleaseConfig

GRAVITY_M_S2 = 9.81


class ReleaseDetector:
    """Per control step: has the partner let go (see the module docstring)?

    Args:
        cfg: ``controller.release``.
        dt: Control period [s].
        grasp_travel_m: ``(closer, farther)`` [m]: how far the object lets the grasps move from their
            start's distance.
        weight_n: The object's weight :math:`W` [N].
        tare_sensor: The F/T tare (the force read at the grasp), sensor frame [N], shape (3,).
        event: ``event(t, kind, **fields)`` records an event.
    """

    def __init__(self, cfg: ReleaseConfig, dt: float, grasp_travel_m: tuple[float, float], weight_n: float,
                 tare_sensor: npt.ArrayLike, event: Callable[..., None]):
        self.cfg, self.dt, self._event = cfg, float(dt), event
        self.closer, self.farther = (float(x) for x in grasp_travel_m)
        self.weight_n = float(weight_n)
        self.tare_sensor = np.asarray(tare_sensor, dtype=float)
        self.d0: float | None = None
        self.released = False
        self._away_s = self._weight_s = 0.0
        self.partner_share_n: float | None = None  # W_h, at the first step

    def step(self, t: float, tool_pos: np.ndarray, tool_rot: np.ndarray, hand_pos: np.ndarray | None,
             force: np.ndarray) -> bool:
        """True once the partner has let go. ``hand_pos`` is the MoCap hand, None while the stream is not
        usable; ``force`` the F/T reading (tared, world frame); ``tool_rot`` the sensor's rotation."""
        if self.released or not self.cfg.enabled:
            return self.released
        cfg = self.cfg
        if self.partner_share_n is None:
            # W_h = W - W_r, the robot's share W_r = -f_tare,z
            self.partner_share_n = self.weight_n + float((tool_rot @ self.tare_sensor)[2])
        if hand_pos is not None:
            d = math.dist(hand_pos.tolist(), tool_pos.tolist())  # on floats: math.dist iterates
            if self.d0 is None:
                self.d0 = d
            outside = d < self.d0 - self.closer - cfg.distance_margin_m or d > self.d0 + self.farther + \
                cfg.distance_margin_m
            self._away_s = self._away_s + self.dt if outside else 0.0
            if self._away_s >= cfg.hold_s:
                return self._release(t, "distance", distance_m=d, start_distance_m=self.d0)
        share = self.partner_share_n
        if share >= cfg.min_partner_share_n:
            raw = force + tool_rot.dot(self.tare_sensor)
            rx, ry, rz = raw.tolist()
            gap = math.sqrt(rx**2 + ry**2 + (rz + self.weight_n) ** 2)
            self._weight_s = self._weight_s + self.dt if gap < cfg.weight_tolerance * share else 0.0
            if self._weight_s >= cfg.hold_s:
                return self._release(t, "weight", force_n=math.sqrt(float(raw @ raw)), weight_n=self.weight_n)
        return False

    def _release(self, t: float, reason: str, **fields: float) -> bool:
        self.released = True
        self._event(t, "partner_released", reason=reason, **fields)
        return True


def object_weight_n(mass_kg: float) -> float:
    """The weight of ``mass_kg`` [N]."""
    return mass_kg * GRAVITY_M_S2
