"""The one Kairos URDF gives the same tool pose and Jacobian in pinocchio, MuJoCo and PyBullet."""

from __future__ import annotations

import mujoco
import numpy as np
import pinocchio as pin
import pybullet as pb
import pytest

from aci_cli.robot import kairos
from aci_cli.robot.pybullet_loader import load_pybullet

N_CONFIGS = 50
TOL = 1e-6


def _random_configurations(n: int, seed: int = 7) -> np.ndarray:
    """n configurations within the joint limits (base within +-3 m, joints within +-2 pi)."""
    rng = np.random.default_rng(seed)
    q_min, q_max, _ = kairos.joint_limits()
    lo = np.maximum(q_min, [-3.0, -3.0] + [-2 * np.pi] * 7)
    hi = np.minimum(q_max, [3.0, 3.0] + [2 * np.pi] * 7)
    return rng.uniform(lo, hi, size=(n, kairos.N_JOINTS))


def _pinocchio(q: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    model = kairos.load_pinocchio()
    data = model.createData()
    fid = model.getFrameId(kairos.TOOL_FRAME)
    pin.computeJointJacobians(model, data, q)
    pin.updateFramePlacements(model, data)
    J = pin.getFrameJacobian(model, data, fid, pin.ReferenceFrame.LOCAL_WORLD_ALIGNED)
    T = data.oMf[fid]
    return T.translation.copy(), T.rotation.copy(), J


class _MuJoCo:
    def __init__(self):
        self.model = kairos.load_mujoco()
        self.data = mujoco.MjData(self.model)
        self.body = self.model.body(kairos.TOOL_FRAME).id

    def __call__(self, q: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        self.data.qpos[:] = q
        mujoco.mj_kinematics(self.model, self.data)
        mujoco.mj_comPos(self.model, self.data)
        jac = np.zeros((6, self.model.nv))
        mujoco.mj_jacBody(self.model, self.data, jac[:3], jac[3:], self.body)
        return self.data.xpos[self.body].copy(), self.data.xmat[self.body].reshape(3, 3).copy(), jac


class _PyBullet:
    """Tool pose from getLinkState's URDF link frame (indices 4, 5), not the CoM frame (0, 1)."""

    def __init__(self):
        self.client = pb.connect(pb.DIRECT)
        self.robot = load_pybullet(self.client)
        self.link = self.robot.link_index[kairos.TOOL_FRAME]
        n_dof = sum(
            pb.getJointInfo(self.robot.body, j, physicsClientId=self.client)[2] != pb.JOINT_FIXED
            for j in range(pb.getNumJoints(self.robot.body, physicsClientId=self.client))
        )
        assert n_dof == kairos.N_JOINTS
        # calculateJacobian takes the movable joints in index order; ours are in JOINTS order.
        self.order = np.argsort(self.robot.joint_indices)

    def close(self) -> None:
        pb.disconnect(self.client)

    def __call__(self, q: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        c, body = self.client, self.robot.body
        for value, j in zip(q, self.robot.joint_indices, strict=True):
            pb.resetJointState(body, j, float(value), physicsClientId=c)
        state = pb.getLinkState(
            body, self.link, computeLinkVelocity=1, computeForwardKinematics=1, physicsClientId=c
        )
        pos = np.array(state[4])
        rot = np.array(pb.getMatrixFromQuaternion(state[5])).reshape(3, 3)
        # localPosition is the point's offset from the URDF link-frame origin, in the inertial
        # frame's axes (bullet3 issue #4668; checked here: a CoM-relative offset is 4 cm off).
        # The point is the link-frame origin itself, so the offset is zero.
        q_pb = [float(v) for v in q[self.order]]
        zeros = [0.0] * kairos.N_JOINTS
        lin, ang = pb.calculateJacobian(
            body, self.link, [0.0, 0.0, 0.0], q_pb, zeros, zeros, physicsClientId=c
        )
        jac = np.vstack([np.array(lin), np.array(ang)])
        jac_joints = np.empty_like(jac)
        jac_joints[:, self.order] = jac  # columns back to JOINTS order
        return pos, rot, jac_joints


@pytest.fixture(scope="module")
def pybullet_kairos():
    sim = _PyBullet()
    yield sim
    sim.close()


@pytest.fixture(scope="module")
def samples(pybullet_kairos):
    mj = _MuJoCo()
    out = []
    for q in _random_configurations(N_CONFIGS):
        out.append((q, _pinocchio(q), mj(q), pybullet_kairos(q)))
    return out


def test_configurations_cover_the_workspace():
    qs = _random_configurations(N_CONFIGS)
    assert qs.shape == (N_CONFIGS, kairos.N_JOINTS)
    q_min, q_max, _ = kairos.joint_limits()
    assert np.all(qs >= q_min) and np.all(qs <= q_max)
    # Spread: every arm joint takes both signs, far from the default posture.
    assert np.all(qs[:, kairos.N_BASE :].min(axis=0) < -1.0)
    assert np.all(qs[:, kairos.N_BASE :].max(axis=0) > 1.0)


@pytest.mark.parametrize("other", ["mujoco", "pybullet"])
def test_tool_pose_agrees(samples, other):
    for q, ref, mj, bullet in samples:
        (p_ref, R_ref, _), (p, R, _) = ref, (mj if other == "mujoco" else bullet)
        np.testing.assert_allclose(p, p_ref, atol=TOL, rtol=0, err_msg=f"{other} position at q={q}")
        np.testing.assert_allclose(R, R_ref, atol=TOL, rtol=0, err_msg=f"{other} rotation at q={q}")


@pytest.mark.parametrize("other", ["mujoco", "pybullet"])
def test_world_aligned_jacobian_agrees(samples, other):
    for q, ref, mj, bullet in samples:
        J_ref, J = ref[2], (mj if other == "mujoco" else bullet)[2]
        assert J.shape == (6, kairos.N_JOINTS)
        np.testing.assert_allclose(J, J_ref, atol=TOL, rtol=0, err_msg=f"{other} Jacobian at q={q}")


def test_jacobian_is_the_derivative_of_the_pose(samples):
    """Guards against all three sharing a convention error: central differences of pinocchio's FK."""
    model = kairos.load_pinocchio()
    data = model.createData()
    fid = model.getFrameId(kairos.TOOL_FRAME)
    h = 1e-6
    for q, (_, _, J), *_ in samples[:10]:
        J_fd = np.zeros((6, kairos.N_JOINTS))
        for i in range(kairos.N_JOINTS):
            poses = []
            for sign in (1.0, -1.0):
                dq = np.zeros(kairos.N_JOINTS)
                dq[i] = sign * h
                pin.framesForwardKinematics(model, data, q + dq)
                poses.append((data.oMf[fid].translation.copy(), data.oMf[fid].rotation.copy()))
            (p_plus, R_plus), (p_minus, R_minus) = poses
            J_fd[:3, i] = (p_plus - p_minus) / (2 * h)
            J_fd[3:, i] = pin.log3(R_plus @ R_minus.T) / (2 * h)  # world-frame angular rate
        np.testing.assert_allclose(J, J_fd, atol=1e-6, rtol=0)


def test_pybullet_jacobian_point_is_relative_to_the_link_frame(pybullet_kairos):
    """PyBullet's calculateJacobian localPosition is measured from the URDF link frame, not the CoM.

    The tool link's CoM is 4 cm from its frame, so passing the CoM-to-link-frame offset (what
    the documentation's "around its center of mass" suggests) gives the Jacobian of a point
    4 cm from the link-frame origin, whose Jacobian is what pinocchio and MuJoCo compute.
    """
    sim = pybullet_kairos
    q = _random_configurations(1, seed=3)[0]
    _, _, J_link = sim(q)
    state = pb.getLinkState(sim.robot.body, sim.link, computeForwardKinematics=1, physicsClientId=sim.client)
    com_in_link = np.array(state[2])
    assert np.linalg.norm(com_in_link) > 0.01  # the test means something only if CoM != origin
    link_in_com, _ = pb.invertTransform(state[2], state[3])
    zeros = [0.0] * kairos.N_JOINTS
    lin, _ = pb.calculateJacobian(
        sim.robot.body,
        sim.link,
        list(link_in_com),
        [float(v) for v in q[sim.order]],
        zeros,
        zeros,
        physicsClientId=sim.client,
    )
    np.testing.assert_allclose(J_link, _pinocchio(q)[2], atol=TOL, rtol=0)
    assert np.abs(np.array(lin)[:, sim.order.argsort()] - J_link[:3]).max() > 1e-3
