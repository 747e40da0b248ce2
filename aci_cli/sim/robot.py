"""The simulated Kairos: joints driven in velocity by the whole-body controller; tool pose and twist.

The URDF's fixed links are merged into their parents for speed, so the tool frame is
rebuilt from the wrist_3 link frame and the fixed wrist-to-tool placement that
pinocchio reads from the same URDF.
"""

from __future__ import annotations

import numpy as np
import pybullet as pb

from ..robot.kairos import ARM_JOINTS, JOINTS, TOOL_FRAME, load_pinocchio
from ..robot.pybullet_loader import load_pybullet


def _wrist_to_tool() -> tuple[np.ndarray, np.ndarray]:
    model = load_pinocchio()
    placement = model.frames[model.getFrameId(TOOL_FRAME)].placement
    return np.array(placement.translation), np.array(placement.rotation)


def quat_to_matrix(quat) -> np.ndarray:
    return np.array(pb.getMatrixFromQuaternion(quat)).reshape(3, 3)


POSITION_GAIN = 0.3  # PyBullet's joint servo, on the integral of the commanded velocity
VELOCITY_GAIN = 1.0
MAX_SERVO_LAG = 0.002  # [rad or m] the integrated reference never leads the joint by more


class SimRobot:
    """Velocity-driven Kairos: ``command(qdot, dt)`` holds until the next call.

    Like a real arm's velocity interface (UR speedj), each joint servo tracks the integral
    q_ref of the commanded velocity together with the velocity itself; PyBullet's plain
    VELOCITY_CONTROL motor drifts under load (measured: 0.1 rad/s on wrist 1 for 7.5 N m),
    which would make the rigid grasp compliant. q_ref is kept within MAX_SERVO_LAG of the
    joint so that a blocked joint does not wind up.
    """

    def __init__(self, client: int, q0: np.ndarray):
        self.client = client
        kairos = load_pybullet(client, flags=pb.URDF_MERGE_FIXED_LINKS)
        self.body = kairos.body
        self.joints = list(kairos.joint_indices)
        self.wrist_link = kairos.link_index[ARM_JOINTS[-1].replace("_joint", "_link")]
        self._p_wt, self._R_wt = _wrist_to_tool()
        self.effort = np.array(
            [pb.getJointInfo(self.body, j, physicsClientId=client)[10] for j in self.joints]
        )
        for j, qj in zip(self.joints, q0, strict=True):
            pb.resetJointState(self.body, j, float(qj), 0.0, physicsClientId=client)
        for link in range(-1, pb.getNumJoints(self.body, physicsClientId=client)):
            pb.changeDynamics(self.body, link, linearDamping=0.0, angularDamping=0.0, physicsClientId=client)
        self.q_ref = np.asarray(q0, float).copy()
        n = len(JOINTS)
        self._gains = ([POSITION_GAIN] * n, [VELOCITY_GAIN] * n)
        self.command(np.zeros(n), 0.0)

    def command(self, qdot: np.ndarray, dt: float) -> None:
        q, _ = self.joint_state()
        self.q_ref = np.clip(self.q_ref + qdot * dt, q - MAX_SERVO_LAG, q + MAX_SERVO_LAG)
        pb.setJointMotorControlArray(
            self.body,
            self.joints,
            pb.POSITION_CONTROL,
            targetPositions=self.q_ref.tolist(),
            targetVelocities=qdot.tolist(),
            forces=self.effort.tolist(),
            positionGains=self._gains[0],
            velocityGains=self._gains[1],
            physicsClientId=self.client,
        )

    def joint_state(self) -> tuple[np.ndarray, np.ndarray]:
        states = pb.getJointStates(self.body, self.joints, physicsClientId=self.client)
        return np.array([s[0] for s in states]), np.array([s[1] for s in states])

    def wrist_link_state(self):
        return pb.getLinkState(
            self.body,
            self.wrist_link,
            computeLinkVelocity=1,
            computeForwardKinematics=1,
            physicsClientId=self.client,
        )

    def tool_state(self) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """Tool position, rotation, linear and angular velocity, world frame."""
        state = self.wrist_link_state()
        R_w = quat_to_matrix(state[5])
        p = np.array(state[4]) + R_w @ self._p_wt
        omega = np.array(state[7])
        v = np.array(state[6]) + np.cross(omega, p - np.array(state[0]))  # state[6] is at the CoM
        return p, R_w @ self._R_wt, v, omega

    def attach_point(self) -> tuple[int, int, tuple, tuple]:
        """(body, link, com_position, com_orientation) of the link that carries the tool."""
        state = self.wrist_link_state()
        return self.body, self.wrist_link, state[0], state[1]
