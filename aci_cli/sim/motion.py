"""Motion sources of the partner: where the torso and the hand intend to be as the script advances.

A source is indexed by script time tau, not by wall-clock time: the partner advances tau
only while the robot keeps up (see ``human.Partner``), so a source says what the partner
wants, never when it happens.

- ``ScriptedSource``: straight sub-movements with a minimum-jerk profile (mean speed =
  distance / duration), each followed by a pause, the hand held at a fixed offset from the torso.
- ``RecordedSource``: a CSV in the recorded format, checked and resampled; translated so that
  its first hand sample lands on the scene's grasp point.
"""

from __future__ import annotations

from abc import ABC, abstractmethod
from bisect import bisect_right
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd

from ..config import RecordedMotion, ScenarioError, ScriptedMotion
from .result import MOCAP_COLUMNS


@dataclass(frozen=True)
class Intention:
    torso_pos: np.ndarray
    torso_yaw: float
    hand_pos: np.ndarray
    hand_yaw: float
    hand_vel: np.ndarray  # d hand_pos / d tau
    segment: int  # -1 before the first sub-movement, n after the last
    moving: bool  # inside a sub-movement (not a pause)


class MotionSource(ABC):
    duration: float
    segment_names: list[str]
    segment_intervals: list[int | None]

    @abstractmethod
    def at(self, tau: float) -> Intention: ...


def yaw_matrix(yaw: float) -> np.ndarray:
    """Rotation about the world z axis by ``yaw``."""
    c, s = np.cos(yaw), np.sin(yaw)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def _min_jerk(x: float) -> tuple[float, float]:
    """Position and velocity (per unit of x) of the minimum-jerk profile 10x^3 - 15x^4 + 6x^5."""
    x = min(max(x, 0.0), 1.0)
    return x**3 * (10 - 15 * x + 6 * x**2), 30 * x**2 * (1 - x) ** 2


class ScriptedSource(MotionSource):
    def __init__(
        self, cfg: ScriptedMotion, torso_pos0: np.ndarray, torso_yaw0: float, torso_to_hand: np.ndarray
    ):
        self.torso_pos0 = np.asarray(torso_pos0, float)
        self.yaw = torso_yaw0
        self.hand_offset = yaw_matrix(torso_yaw0) @ np.asarray(torso_to_hand, float)
        self.segment_names = [seg.name for seg in cfg.segments]
        self.segment_intervals = [seg.interval for seg in cfg.segments]
        # Timeline rows: (start, move duration, displacement, offset at the start).
        self._rows = []
        t, offset = cfg.start_pause_s, np.zeros(3)
        for seg in cfg.segments:
            move = seg.distance_m / seg.speed
            delta = np.asarray(seg.direction) * seg.distance_m
            self._rows.append((t, move, delta, offset.copy()))
            t += move + seg.pause_s
            offset = offset + delta
        self._end_of_motion = self._rows[-1][0] + self._rows[-1][1]
        self._starts = [row[0] for row in self._rows]
        self.duration = t

    @property
    def end_of_motion(self) -> float:
        """Script time at which the last sub-movement ends."""
        return self._end_of_motion

    def at(self, tau: float) -> Intention:
        i = bisect_right(self._starts, tau) - 1
        offset, vel, moving = np.zeros(3), np.zeros(3), False
        if i >= 0:
            start, move, delta, base = self._rows[i]
            if tau < start + move:
                x, dx = _min_jerk((tau - start) / move)
                offset, vel, moving = base + x * delta, dx * delta / move, True
            else:
                offset = base + delta
                if i == len(self._rows) - 1:
                    i = len(self._rows)  # the last sub-movement is done
        torso = self.torso_pos0 + offset
        return Intention(torso, self.yaw, torso + self.hand_offset, self.yaw, vel, i, moving)


def read_recorded_motion(path: str | Path) -> pd.DataFrame:
    """Read and check a recorded-motion CSV; a ScenarioError names the file, the column and the reason."""
    path = Path(path)
    if not path.is_file():
        raise ScenarioError(path, "", "recorded motion file not found")
    try:
        frame = pd.read_csv(path)
    except Exception as exc:  # pandas raises several parser error types
        raise ScenarioError(path, "", f"not a readable CSV: {exc}") from None
    missing = [c for c in MOCAP_COLUMNS if c not in frame.columns]
    if missing:
        raise ScenarioError(path, missing[0], f"missing column (needs {', '.join(MOCAP_COLUMNS)})")
    for column in MOCAP_COLUMNS:
        values = pd.to_numeric(frame[column], errors="coerce")
        if values.isna().any():
            row = int(values.isna().to_numpy().argmax()) + 2
            raise ScenarioError(path, column, f"non-numeric or empty value on line {row}")
        frame[column] = values.astype(float)
    if len(frame) < 2:
        raise ScenarioError(path, "t", "needs at least two samples")
    if not np.all(np.diff(frame["t"].to_numpy()) > 0):
        raise ScenarioError(path, "t", "times must be strictly increasing")
    return frame[list(MOCAP_COLUMNS)]


class RecordedSource(MotionSource):
    """Replays a recording, resampled to ``rate_hz`` by linear interpolation (yaw unwrapped first)."""

    def __init__(self, cfg: RecordedMotion, hand_pos0: np.ndarray, rate_hz: float = 200.0):
        frame = read_recorded_motion(cfg.file)
        t_raw = frame["t"].to_numpy() - frame["t"].iloc[0]
        self.t = np.arange(0.0, t_raw[-1] + 1e-12, 1.0 / rate_hz)
        shift = np.asarray(hand_pos0, float) - frame[["hand_x", "hand_y", "hand_z"]].iloc[0].to_numpy()

        def col(name: str, unwrap: bool = False) -> np.ndarray:
            raw = frame[name].to_numpy()
            return np.interp(self.t, t_raw, np.unwrap(raw) if unwrap else raw)

        self.torso = np.column_stack([col(f"torso_{a}") for a in "xyz"]) + shift
        self.hand = np.column_stack([col(f"hand_{a}") for a in "xyz"]) + shift
        self.torso_yaw = col("torso_yaw", unwrap=True)
        self.hand_yaw = col("hand_yaw", unwrap=True)
        self.hand_vel = (
            np.gradient(self.hand, self.t, axis=0) if len(self.t) > 1 else np.zeros_like(self.hand)
        )
        self.duration = float(self.t[-1])
        self.end_of_motion = self.duration
        self.segment_names = ["recorded"]
        self.segment_intervals = [None]

    def at(self, tau: float) -> Intention:
        # The last sample at or before tau holds until the next one.
        i = int(np.clip(np.searchsorted(self.t, tau, side="right") - 1, 0, len(self.t) - 1))
        moving = tau < self.duration
        return Intention(
            self.torso[i],
            float(self.torso_yaw[i]),
            self.hand[i],
            float(self.hand_yaw[i]),
            self.hand_vel[i] if moving else np.zeros(3),
            0 if moving else 1,
            moving,
        )
