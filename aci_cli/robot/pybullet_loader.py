"""Loads the Kairos URDF into a PyBullet client and maps its joints and links by name."""

from __future__ import annotations

import os
import sys
from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import dataclass

import pybullet as pb

from .kairos import JOINTS, URDF_PATH


@dataclass(frozen=True)
class PyBulletKairos:
    """Body id, the controllable joint indices in ``JOINTS`` order, and link indices by name."""

    body: int
    joint_indices: tuple[int, ...]
    link_index: dict[str, int]


@contextmanager
def _quiet_stdout() -> Iterator[None]:
    """Silence the C-level stdout (the URDF importer prints every merged link)."""
    sys.stdout.flush()
    saved = os.dup(1)
    with open(os.devnull, "w") as devnull:
        os.dup2(devnull.fileno(), 1)
    try:
        yield
    finally:
        os.dup2(saved, 1)
        os.close(saved)


def load_pybullet(client: int, flags: int = 0) -> PyBulletKairos:
    """Load the Kairos with its base fixed to the world (the planar joints move it)."""
    with _quiet_stdout():
        body = pb.loadURDF(str(URDF_PATH), useFixedBase=True, flags=flags, physicsClientId=client)
    by_name: dict[str, int] = {}
    link_index: dict[str, int] = {}
    for j in range(pb.getNumJoints(body, physicsClientId=client)):
        info = pb.getJointInfo(body, j, physicsClientId=client)
        by_name[info[1].decode()] = j
        link_index[info[12].decode()] = j
    return PyBulletKairos(body, tuple(by_name[name] for name in JOINTS), link_index)
