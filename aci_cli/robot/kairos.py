"""The Kairos description: URDF path, joint order, default posture, and its pinocchio and MuJoCo loaders.

One URDF is the single source. Joint order everywhere (q, qdot, limits):
``base_x, base_y, base_yaw`` (the omnidirectional base as three planar joints),
then the six UR16e joints. This module imports no simulator, so the controller may use it.
"""

from __future__ import annotations

from functools import cache
from pathlib import Path

import numpy as np

URDF_PATH = Path(__file__).with_name("description") / "kairos.urdf"

BASE_JOINTS = ("base_x", "base_y", "base_yaw")
ARM_JOINTS = (
    "shoulder_pan_joint",
    "shoulder_lift_joint",
    "elbow_joint",
    "wrist_1_joint",
    "wrist_2_joint",
    "wrist_3_joint",
)
JOINTS = BASE_JOINTS + ARM_JOINTS
N_BASE = len(BASE_JOINTS)
N_JOINTS = len(JOINTS)

TOOL_FRAME = "tool_link"
FT_SENSOR_FRAME = "ft_sensor_link"

# Elbow up, wrist away from its singularities, tool 0.95 m ahead of the base centre at 1.0 m
# height with its z axis (the grasp direction) along the base's +x, toward the partner.
Q_DEF_ARM = (2.796, -1.185, 1.755, -0.570, 1.225, -1.571)


def default_configuration(base_xy_yaw: tuple[float, float, float] = (0.0, 0.0, 0.0)) -> np.ndarray:
    """q with the base at ``base_xy_yaw`` and the arm at its default posture q_def."""
    return np.array([*base_xy_yaw, *Q_DEF_ARM], dtype=float)


@cache
def load_pinocchio():
    """The pinocchio model (the controller's kinematics); make a Data per user."""
    import pinocchio as pin

    model = pin.buildModelFromUrdf(str(URDF_PATH))
    names = tuple(model.names[1:])
    if names != JOINTS:
        raise RuntimeError(f"{URDF_PATH}: joint order {names} differs from {JOINTS}")
    return model


def load_mujoco():
    """A MuJoCo model of the same URDF, for mink. Fixed links stay bodies (fusestatic=false)."""
    import mujoco

    model = mujoco.MjModel.from_xml_path(str(URDF_PATH))
    names = tuple(model.joint(i).name for i in range(model.njnt))
    if names != JOINTS:
        raise RuntimeError(f"{URDF_PATH}: MuJoCo joint order {names} differs from {JOINTS}")
    return model


def joint_limits() -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(q_min, q_max, qdot_max) in joint order, read from the URDF."""
    model = load_pinocchio()
    return (
        np.array(model.lowerPositionLimit, dtype=float),
        np.array(model.upperPositionLimit, dtype=float),
        np.array(model.velocityLimit, dtype=float),
    )
