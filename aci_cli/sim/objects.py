"""The carried objects, built between the tool and the partner's hand, each with a grasp marker at both ends.

- ``rigid_rod``: one box welded to the tool and to the hand: transmits every wrench.
- ``rope``: a chain of capsules joined by point-to-point constraints (no bending or
  torsion stiffness), hung with its slack as a sag between the grasps: it transmits
  no force while slack, pulls when taut and never pushes. The capsules are plain rigid
  bodies (maximal coordinates): Bullet solves their point-to-point constraints more
  cheaply than those between one-body multibodies. Taut, the tension is the fibres'
  stretch, a spring-damper between the grasps (``Rope.axial_rigidity_n``): Bullet's chain
  alone does not hold a pull once it is tied to the robot (measured: 2 g links between a
  1 kg hand and the robot, pulled with a steady 10 N, crept 35 cm past the rope's length,
  whatever the solver iterations; tied to a static anchor, 1 cm).
- ``bag``: ``bag.BagObject``, taut when pulled, soft when pushed or bent, in a soft hand.
- ``sheet`` (``sheet.py``): a cloth between two grip bars carrying a manikin; it needs a
  deformable world (``needs_deformable_world``).

``force_on_tool()`` is the force the object exerts on the robot (world frame): what an
ideal F/T sensor between tool and object reads.
"""

from __future__ import annotations

import math
from abc import ABC, abstractmethod
from dataclasses import dataclass

import numpy as np
import pybullet as pb

from ..config import Bag, RigidRod, Rope, Sheet

HAND_RADIUS_M = 0.045
HAND_RGBA = [0.9, 0.75, 0.6, 1]
_IDENTITY = (0.0, 0.0, 0.0, 1.0)
_ZERO3 = np.zeros(3)
_ZERO3.flags.writeable = False


def body_state(client: int, body: int, link: int = -1) -> tuple[np.ndarray, tuple, np.ndarray, np.ndarray]:
    """Centre-of-mass position, orientation quaternion, linear and angular velocity (world) of a
    body's base (``link`` -1) or link."""
    if link < 0:
        pos, orn = pb.getBasePositionAndOrientation(body, physicsClientId=client)
        lin, ang = pb.getBaseVelocity(body, physicsClientId=client)
    else:
        st = pb.getLinkState(body, link, computeLinkVelocity=1, physicsClientId=client)
        pos, orn, lin, ang = st[0], st[1], st[6], st[7]
    return np.array(pos), orn, np.array(lin), np.array(ang)


@dataclass(frozen=True)
class Hand:
    """The partner's hand: a body, or a link of the object's multibody (link -1 is a base)."""

    client: int
    body: int
    link: int = -1

    def state(self) -> tuple[np.ndarray, tuple, np.ndarray, np.ndarray]:
        """Position, orientation quaternion, linear and angular velocity (world)."""
        return body_state(self.client, self.body, self.link)

    def push(self, force: np.ndarray, torque: np.ndarray, pos: np.ndarray | None = None) -> None:
        """Apply a force at the hand's centre and a torque, world frame, for the next physics step.

        ``pos``: the hand's position if already read this step (else it is read).
        """
        if pos is None:
            pos = self.state()[0]
        pb.applyExternalForce(
            self.body, self.link, force.tolist(), pos.tolist(), pb.WORLD_FRAME, physicsClientId=self.client
        )
        pb.applyExternalTorque(
            self.body, self.link, torque.tolist(), pb.WORLD_FRAME, physicsClientId=self.client
        )


def _relative_frame(com_pos, com_orn, world_pos, world_orn=(0.0, 0.0, 0.0, 1.0)):
    """A world pose expressed in a body's centre-of-mass frame (PyBullet's constraint frames)."""
    inv_pos, inv_orn = pb.invertTransform(com_pos, com_orn)
    return pb.multiplyTransforms(inv_pos, inv_orn, world_pos, world_orn)


def weld_to_tool(client: int, robot_attach, body: int, pos, orn) -> int:
    """A fixed constraint from the tool's link to ``body`` (its base at world pose ``pos, orn``).

    ``getConstraintState`` of it reports, in the world frame, the force ``body`` exerts on the tool.
    """
    robot_body, link, com_pos, com_orn = robot_attach
    parent_pos, parent_orn = _relative_frame(com_pos, com_orn, pos, orn)
    constraint = pb.createConstraint(
        robot_body,
        link,
        body,
        -1,
        pb.JOINT_FIXED,
        [0, 0, 0],
        parent_pos,
        [0, 0, 0],
        parent_orn,
        [0, 0, 0, 1],
        physicsClientId=client,
    )
    pb.changeConstraint(constraint, maxForce=1e5, physicsClientId=client)
    return constraint


def _hand_shapes(client: int) -> tuple[int, int]:
    """Collision and visual shapes of the partner's hand (a sphere)."""
    col = pb.createCollisionShape(pb.GEOM_SPHERE, radius=HAND_RADIUS_M, physicsClientId=client)
    vis = pb.createVisualShape(
        pb.GEOM_SPHERE, radius=HAND_RADIUS_M, rgbaColor=HAND_RGBA, physicsClientId=client
    )
    return col, vis


def _quat_z_to(direction: np.ndarray) -> tuple[float, float, float, float]:
    """The shortest rotation taking +z onto ``direction`` (capsules and cylinders lie along z)."""
    z = np.array([0.0, 0.0, 1.0])
    d = direction / np.linalg.norm(direction)
    axis = np.cross(z, d)
    s = np.linalg.norm(axis)
    if s < 1e-9:
        return (0.0, 0.0, 0.0, 1.0) if d[2] > 0 else (1.0, 0.0, 0.0, 0.0)
    angle = np.arctan2(s, float(z @ d))
    return tuple(pb.getQuaternionFromAxisAngle((axis / s).tolist(), float(angle)))


class SimObject(ABC):
    """An object held by the tool (robot side) and the hand (partner side)."""

    hand: Hand

    def __init__(self, client: int):
        self.client = client
        self.bodies: list[int] = []

    @abstractmethod
    def force_on_tool(self) -> np.ndarray: ...

    def apply_forces(self) -> None:  # noqa: B027 - a hook with a default, not an abstract method
        """Internal spring forces, once per physics step (constraint-only objects have none)."""

    @abstractmethod
    def markers(self) -> tuple[np.ndarray, np.ndarray]:
        """World positions of the robot-side and the partner-side grasp markers."""

    def load_lost(self) -> str | None:
        """Why the carried load has fallen (off the object, to the ground), or None while it is carried."""
        return None

    def positions(self) -> np.ndarray:
        return np.array(
            [pb.getBasePositionAndOrientation(b, physicsClientId=self.client)[0] for b in self.bodies]
        )

    def _ignore_collisions_with(self, body: int) -> None:
        for mine in self.bodies:
            for my_link in range(-1, pb.getNumJoints(mine, physicsClientId=self.client)):
                for link in range(-1, pb.getNumJoints(body, physicsClientId=self.client)):
                    pb.setCollisionFilterPair(mine, body, my_link, link, 0, physicsClientId=self.client)


class RigidRodObject(SimObject):
    """The rod and the partner's hand are one multibody (the hand a fixed link at the far end), so
    the partner's grasp is exactly rigid; the tool holds the near end through a fixed constraint."""

    def __init__(
        self,
        client: int,
        cfg: RigidRod,
        robot_attach,
        tool_pos: np.ndarray,
        hand_pos: np.ndarray,
        hand_yaw: float,
        hand_mass: float,
    ):
        super().__init__(client)
        axis = hand_pos - tool_pos
        self.length = float(np.linalg.norm(axis))
        u = axis / self.length
        yaw = float(np.arctan2(u[1], u[0]))
        pitch = float(-np.arcsin(np.clip(u[2], -1.0, 1.0)))
        orn = pb.getQuaternionFromEuler([0.0, pitch, yaw])
        half = [self.length / 2, cfg.section_m / 2, cfg.section_m / 2]
        col = pb.createCollisionShape(pb.GEOM_BOX, halfExtents=half, physicsClientId=client)
        vis = pb.createVisualShape(
            pb.GEOM_BOX, halfExtents=half, rgbaColor=[0.8, 0.8, 0.85, 1], physicsClientId=client
        )
        hand_col, hand_vis = _hand_shapes(client)
        _, hand_orn_in_rod = pb.multiplyTransforms(
            *pb.invertTransform([0, 0, 0], orn), [0, 0, 0], pb.getQuaternionFromEuler([0.0, 0.0, hand_yaw])
        )
        centre = (tool_pos + hand_pos) / 2
        self.rod = pb.createMultiBody(
            cfg.mass_kg,
            col,
            vis,
            centre.tolist(),
            orn,
            linkMasses=[hand_mass],
            linkCollisionShapeIndices=[hand_col],
            linkVisualShapeIndices=[hand_vis],
            linkPositions=[[self.length / 2, 0, 0]],
            linkOrientations=[hand_orn_in_rod],
            linkInertialFramePositions=[[0, 0, 0]],
            linkInertialFrameOrientations=[[0, 0, 0, 1]],
            linkParentIndices=[0],
            linkJointTypes=[pb.JOINT_FIXED],
            linkJointAxis=[[0, 0, 1]],
            physicsClientId=client,
        )
        self.bodies = [self.rod]
        self.hand = Hand(client, self.rod, 0)
        self._ignore_collisions_with(robot_attach[0])
        self.tool_constraint = weld_to_tool(client, robot_attach, self.rod, centre.tolist(), orn)

    def force_on_tool(self) -> np.ndarray:
        # A fixed constraint reports, in the world frame, the force its child exerts on its parent.
        return np.array(pb.getConstraintState(self.tool_constraint, physicsClientId=self.client)[:3])

    def markers(self) -> tuple[np.ndarray, np.ndarray]:
        pos, orn = pb.getBasePositionAndOrientation(self.rod, physicsClientId=self.client)
        axis = np.array(pb.getMatrixFromQuaternion(orn)).reshape(3, 3)[:, 0]
        centre = np.array(pos)
        return centre - axis * self.length / 2, centre + axis * self.length / 2


def sag_curve(start: np.ndarray, end: np.ndarray, length: float, n: int) -> np.ndarray:
    """n+1 points, evenly spaced in arc length, of a parabola of arc ``length`` hanging from start to end."""
    chord = end - start
    span = float(np.linalg.norm(chord))
    if length <= span + 1e-9:
        return np.linspace(start, end, n + 1)
    s = np.linspace(0.0, 1.0, 2001)
    down = np.array([0.0, 0.0, -1.0])

    def curve(h: float) -> np.ndarray:
        return start + np.outer(s, chord) + np.outer(4 * h * s * (1 - s), down)

    def arc(h: float) -> float:
        return float(np.sum(np.linalg.norm(np.diff(curve(h), axis=0), axis=1)))

    lo, hi = 0.0, length
    for _ in range(60):
        mid = (lo + hi) / 2
        lo, hi = (mid, hi) if arc(mid) < length else (lo, mid)
    pts = curve(lo)
    cum = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(pts, axis=0), axis=1))])
    targets = np.linspace(0.0, cum[-1], n + 1)
    return np.column_stack([np.interp(targets, cum, pts[:, k]) for k in range(3)])


class RopeObject(SimObject):
    def __init__(
        self,
        client: int,
        cfg: Rope,
        robot_attach,
        tool_pos: np.ndarray,
        hand_pos: np.ndarray,
        hand_yaw: float,
        hand_mass: float,
    ):
        super().__init__(client)
        pts = sag_curve(tool_pos, hand_pos, cfg.length_m, cfg.links)
        seg = cfg.length_m / cfg.links
        self.half = seg / 2
        mass = cfg.mass_kg / cfg.links
        col = pb.createCollisionShape(
            pb.GEOM_CAPSULE,
            radius=cfg.radius_m,
            height=max(seg - 2 * cfg.radius_m, 1e-3),
            physicsClientId=client,
        )
        vis = pb.createVisualShape(
            pb.GEOM_CAPSULE,
            radius=cfg.radius_m,
            length=seg,
            rgbaColor=[0.85, 0.7, 0.3, 1],
            physicsClientId=client,
        )
        for a, b in zip(pts[:-1], pts[1:], strict=True):
            body = pb.createMultiBody(
                mass,
                col,
                vis,
                ((a + b) / 2).tolist(),
                _quat_z_to(b - a),
                useMaximalCoordinates=True,
                physicsClientId=client,
            )
            pb.changeDynamics(body, -1, linearDamping=0.3, angularDamping=0.3, physicsClientId=client)
            self.bodies.append(body)
        for i, a in enumerate(self.bodies):
            for b in self.bodies[i + 1 :]:
                pb.setCollisionFilterPair(a, b, -1, -1, 0, physicsClientId=client)
        hand_body = pb.createMultiBody(
            hand_mass,
            *_hand_shapes(client),
            hand_pos.tolist(),
            pb.getQuaternionFromEuler([0.0, 0.0, hand_yaw]),
            physicsClientId=client,
        )
        self.hand = Hand(client, hand_body)
        robot_body, link, com_pos, com_orn = robot_attach
        self._ignore_collisions_with(robot_body)
        self._ignore_collisions_with(hand_body)
        for a, b in zip(self.bodies[:-1], self.bodies[1:], strict=True):
            cid = pb.createConstraint(
                a,
                -1,
                b,
                -1,
                pb.JOINT_POINT2POINT,
                [0, 0, 0],
                [0, 0, self.half],
                [0, 0, -self.half],
                physicsClientId=client,
            )
            pb.changeConstraint(cid, maxForce=1e4, physicsClientId=client)
        tool_local, _ = _relative_frame(com_pos, com_orn, tool_pos.tolist())
        self.tool_constraint = pb.createConstraint(
            robot_body,
            link,
            self.bodies[0],
            -1,
            pb.JOINT_POINT2POINT,
            [0, 0, 0],
            tool_local,
            [0, 0, -self.half],
            physicsClientId=client,
        )
        # The hand (a multibody) is the parent: PyBullet joins a multibody to a rigid body, not the reverse.
        self.hand_constraint = pb.createConstraint(
            hand_body,
            -1,
            self.bodies[-1],
            -1,
            pb.JOINT_POINT2POINT,
            [0, 0, 0],
            [0, 0, 0],
            [0, 0, self.half],
            physicsClientId=client,
        )
        for cid in (self.tool_constraint, self.hand_constraint):
            pb.changeConstraint(cid, maxForce=1e4, physicsClientId=client)
        self._robot_link = (robot_body, link, tool_local)
        self._length = cfg.length_m
        self._k, self._c = cfg.axial_rigidity_n / cfg.length_m, cfg.axial_damping_n_s_m
        self.tension = 0.0  # [N] the fibres' pull between the grasps, at the last physics step
        self._pull = _ZERO3  # the same as a force on the tool

    def apply_forces(self) -> None:
        r"""The taut rope's tension between the grasps, :math:`T = \max(0, k (d - L) + c \dot d)` for
        :math:`d > L`, with :math:`k = EA / L`: on the tool toward the hand, on the hand toward the tool."""
        client = self.client
        body, link, tool_local = self._robot_link
        # Positions first: slack is the common case, and this runs at the physics rate.
        com, orn = (pb.getLinkState(body, link, physicsClientId=client)[:2] if link >= 0
                    else pb.getBasePositionAndOrientation(body, physicsClientId=client))
        tool = pb.multiplyTransforms(com, orn, tool_local, _IDENTITY, physicsClientId=client)[0]
        hand = pb.getBasePositionAndOrientation(self.hand.body, physicsClientId=client)[0]
        d = math.dist(tool, hand)
        if d <= self._length:
            self.tension = 0.0
            self._pull = _ZERO3
            return
        com, _, v_com, omega = body_state(client, body, link)
        hand, _, v_hand, _ = self.hand.state()
        tool = np.array(tool)
        v_tool = v_com + np.cross(omega, tool - com)
        u = (hand - tool) / d
        self.tension = max(0.0, self._k * (d - self._length) + self._c * float((v_hand - v_tool) @ u))
        self._pull = self.tension * u
        pb.applyExternalForce(body, link, self._pull.tolist(), tool.tolist(), pb.WORLD_FRAME,
                              physicsClientId=client)
        self.hand.push(-self._pull, np.zeros(3), hand)

    def force_on_tool(self) -> np.ndarray:
        # A point-to-point constraint reports the force on its child; the tool is the parent.
        chain = -np.array(pb.getConstraintState(self.tool_constraint, physicsClientId=self.client)[:3])
        return chain + self._pull

    def _end(self, body: int, sign: float) -> np.ndarray:
        pos, orn = pb.getBasePositionAndOrientation(body, physicsClientId=self.client)
        axis = np.array(pb.getMatrixFromQuaternion(orn)).reshape(3, 3)[:, 2]
        return np.array(pos) + sign * self.half * axis

    def markers(self) -> tuple[np.ndarray, np.ndarray]:
        return self._end(self.bodies[0], -1.0), self._end(self.bodies[-1], 1.0)


def needs_deformable_world(cfg: RigidRod | Rope | Bag | Sheet) -> bool:
    """Whether the object has a soft body, so that the world must be a deformable one."""
    return cfg.kind == "sheet"


def build_object(
    client: int,
    cfg: RigidRod | Rope | Bag | Sheet,
    robot_attach,
    tool_pos,
    hand_pos,
    hand_yaw: float,
    hand_mass: float,
) -> SimObject:
    """The object from the tool to the partner's grasp, with the partner's hand (``SimObject.hand``)."""
    from .bag import BagObject  # bag.py and sheet.py build on this module's SimObject and helpers
    from .sheet import SheetObject

    builders = {"rigid_rod": RigidRodObject, "rope": RopeObject, "bag": BagObject, "sheet": SheetObject}
    return builders[cfg.kind](
        client,
        cfg,
        robot_attach,
        np.asarray(tool_pos, float),
        np.asarray(hand_pos, float),
        hand_yaw,
        hand_mass,
    )
