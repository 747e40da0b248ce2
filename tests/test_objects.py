"""Carried objects in real PyBullet (DIRECT): the rope transmits no force while slack, pulls when taut and
never pushes; the rigid rod transmits the hand's force to the tool; grasp markers sit at the object's ends."""

from __future__ import annotations

import numpy as np
import pybullet as pb
import pytest

from aci_cli.config import RigidRod, Rope
from aci_cli.robot.kairos import default_configuration
from aci_cli.sim.objects import HAND_RADIUS_M, RigidRodObject, RopeObject, build_object, sag_curve
from aci_cli.sim.robot import SimRobot
from aci_cli.sim.world import World

TOOL = np.array([0.0, 0.0, 1.0])
ROPE = Rope(kind="rope", length_m=1.3, slack_m=0.35, links=24, mass_kg=0.05)
ROD = RigidRod(kind="rigid_rod", length_m=1.0, mass_kg=1.5)
G = 9.81


@pytest.fixture
def world():
    with World(1000.0) as w:
        yield w


def _anchor(world: World) -> tuple:
    """A static body at TOOL: an immovable robot."""
    body = pb.createMultiBody(0.0, -1, -1, TOOL.tolist(), physicsClientId=world.client)
    return body, -1, TOOL.tolist(), (0.0, 0.0, 0.0, 1.0)


def _mean_force(world: World, obj, steps: int, each_step=None) -> np.ndarray:
    forces = []
    for _ in range(steps):
        if each_step is not None:
            each_step()
        obj.apply_forces()
        world.step()
        forces.append(obj.force_on_tool())
    return np.mean(forces[-steps // 4:], axis=0)


class HeldRope:
    """A rope between the anchor and a hand held in place (position-controlled) by a world constraint."""

    def __init__(self, world: World, hand0: np.ndarray):
        self.world = world
        self.obj = build_object(world.client, ROPE, _anchor(world), TOOL, hand0, 0.0, 1.0)
        self.target = hand0.copy()
        self.hold = pb.createConstraint(self.obj.hand.body, -1, -1, -1, pb.JOINT_POINT2POINT, [0, 0, 0],
                                        [0, 0, 0], hand0.tolist(), physicsClientId=world.client)
        pb.changeConstraint(self.hold, maxForce=1e4, physicsClientId=world.client)

    def move_to(self, target: np.ndarray, steps: int = 300) -> list[np.ndarray]:
        """Ramp the hand to ``target``; the raw force on the tool at every step."""
        start, forces = self.target, []
        for a in np.linspace(0.0, 1.0, steps):
            pb.changeConstraint(self.hold, (start + (target - start) * a).tolist(), maxForce=1e4,
                                physicsClientId=self.world.client)
            self.obj.apply_forces()
            self.world.step()
            forces.append(self.obj.force_on_tool())
        self.target = target.copy()
        return forces

    def settle(self, steps: int = 800) -> np.ndarray:
        return _mean_force(self.world, self.obj, steps)


# --- sag curve -------------------------------------------------------------------------------


def test_sag_curve_hangs_with_the_rope_length():
    start, end = np.array([0.0, 0.0, 1.0]), np.array([0.9, 0.3, 1.2])
    pts = sag_curve(start, end, 1.3, 24)
    assert pts.shape == (25, 3)
    np.testing.assert_allclose(pts[0], start, atol=1e-9)
    np.testing.assert_allclose(pts[-1], end, atol=1e-3)
    seg = np.linalg.norm(np.diff(pts, axis=0), axis=1)
    assert seg.sum() == pytest.approx(1.3, rel=2e-3)
    np.testing.assert_allclose(seg, 1.3 / 24, rtol=0.02)  # evenly spaced in arc length
    chord_z = start[2] + (end[2] - start[2]) * np.linspace(0, 1, 25)
    assert np.all(pts[1:-1, 2] < chord_z[1:-1])  # it sags below the chord
    np.testing.assert_allclose(pts[:, 0] * 0.3 - pts[:, 1] * 0.9, 0.0, atol=1e-9)  # in the vertical plane


def test_sag_curve_taut_is_the_straight_chord():
    start, end = np.zeros(3), np.array([1.0, 0.0, 0.0])
    np.testing.assert_allclose(sag_curve(start, end, 1.0, 4), np.linspace(start, end, 5))


# --- rope ------------------------------------------------------------------------------------


def test_rope_markers_at_the_grasps_and_static_load(world):
    hand0 = TOOL + np.array([ROPE.grasp_distance_m, 0.0, 0.0])
    rope = HeldRope(world, hand0)
    assert isinstance(rope.obj, RopeObject)
    assert len(rope.obj.bodies) == ROPE.links
    robot_marker, human_marker = rope.obj.markers()
    np.testing.assert_allclose(robot_marker, TOOL, atol=1e-6)
    np.testing.assert_allclose(human_marker, hand0, atol=1e-6)
    np.testing.assert_allclose(rope.obj.hand.state()[0], hand0, atol=1e-9)
    f0 = rope.settle(1000)
    # a rope hung symmetrically between two grasps: each carries half its weight, pulled toward the sag
    assert f0[2] == pytest.approx(-ROPE.mass_kg * G / 2, rel=0.05)
    assert f0[0] > 0 and abs(f0[1]) < 1e-6
    np.testing.assert_allclose(rope.obj.markers()[0], TOOL, atol=2e-3)


def test_rope_slack_transmits_nothing_taut_pulls_toward_hand(world):
    u = np.array([1.0, 0.0, 0.0])
    hand0 = TOOL + u * ROPE.grasp_distance_m
    rope = HeldRope(world, hand0)
    f0 = rope.settle(1000)  # tare: the static weight share
    for pull in (0.1, 0.2, 0.3):  # less than the slack (0.35)
        rope.move_to(hand0 + u * pull)
        tared = rope.settle()
        assert np.linalg.norm(tared - f0) < 0.5, (pull, tared - f0)
    rope.move_to(hand0 + u * 0.40, 600)  # 0.05 m past taut
    taut = rope.settle() - f0
    assert np.linalg.norm(taut) > 15.0
    direction = taut / np.linalg.norm(taut)
    to_hand = rope.obj.hand.state()[0] - TOOL
    assert direction @ to_hand / np.linalg.norm(to_hand) > 0.99


def test_rope_taut_pull_in_another_direction(world):
    u = np.array([0.6, 0.8, 0.0])
    hand0 = TOOL + u * ROPE.grasp_distance_m
    rope = HeldRope(world, hand0)
    f0 = rope.settle(800)
    target = TOOL + np.array([0.6, 0.8, 0.3]) / np.linalg.norm([0.6, 0.8, 0.3]) * 1.36
    rope.move_to(target, 500)
    taut = rope.settle() - f0
    assert np.linalg.norm(taut) > 5.0
    direction = taut / np.linalg.norm(taut)
    assert direction @ (target - TOOL) / np.linalg.norm(target - TOOL) > 0.98


def test_taut_rope_holds_a_steady_pull_against_the_robot():
    """The partner pulls the hand away with a steady force, the robot holds: the rope stretches by
    T / (EA / L) and the tool feels the pull (the chain of light links alone crept 35 cm at 10 N)."""
    with World(1000.0) as world:
        robot = SimRobot(world.client, default_configuration())
        tool = robot.tool_state()[0]
        u = np.array([1.0, 0.0, 0.0])
        obj = build_object(world.client, ROPE, robot.attach_point(), tool, tool + u * ROPE.grasp_distance_m,
                           0.0, 1.0)
        k = ROPE.axial_rigidity_n / ROPE.length_m
        zero = np.zeros(len(robot.joints))
        for pull in (10.0, 40.0, 60.0):
            readings, stretch = [], []
            for step in range(1500):
                robot.command(zero)
                robot.servo(world.dt)
                hand = obj.hand.state()[0]
                obj.hand.push(np.array([0.0, 0.0, G]) + pull * u, np.zeros(3), hand)
                obj.apply_forces()
                world.step()
                if step >= 1000:
                    readings.append(obj.force_on_tool() @ u)
                    grasps = obj.hand.state()[0] - robot.tool_state()[0]
                    stretch.append(np.linalg.norm(grasps) - ROPE.length_m)
            assert np.mean(readings) == pytest.approx(pull, rel=0.03)
            assert np.mean(stretch) == pytest.approx(pull / k, abs=5e-4)
            assert obj.tension == pytest.approx(pull, rel=0.05)


def _first_link_axis(obj: RopeObject) -> np.ndarray:
    """Unit vector along the rope's first link, from the tool outward."""
    orn = pb.getBasePositionAndOrientation(obj.bodies[0], physicsClientId=obj.client)[1]
    return np.array(pb.getMatrixFromQuaternion(orn)).reshape(3, 3)[:, 2]


def test_rope_never_pushes(world):
    u = np.array([1.0, 0.0, 0.0])
    hand0 = TOOL + u * ROPE.grasp_distance_m
    rope = HeldRope(world, hand0)
    rope.settle(800)
    along, magnitude = [], []
    for target in (hand0 - u * 0.3, hand0 - u * 0.6 + np.array([0, 0.1, 0.1]), hand0 - u * 0.5):
        start = rope.target
        for a in np.linspace(0.0, 1.0, 400):  # push the hand toward the tool, step by step
            pb.changeConstraint(rope.hold, (start + (target - start) * a).tolist(), maxForce=1e4,
                                physicsClientId=world.client)
            rope.obj.apply_forces()
            world.step()
            f = rope.obj.force_on_tool()
            along.append(f @ _first_link_axis(rope.obj))
            magnitude.append(np.linalg.norm(f))
        rope.target = target
        rope.settle(300)
    # the force on the tool is always a pull along the rope (tension), never a push (compression) ...
    assert min(along) > -0.01
    # ... and small (the rope's weight and its swing) while the grasps come closer at ~1 m/s
    assert max(magnitude) < 1.5


# --- rigid rod -------------------------------------------------------------------------------


def _rod(world: World, hand0: np.ndarray, hand_yaw: float = 0.3) -> RigidRodObject:
    obj = build_object(world.client, ROD, _anchor(world), TOOL, hand0, hand_yaw, 1.0)
    assert isinstance(obj, RigidRodObject)
    return obj


def test_rod_markers_at_the_ends(world):
    hand0 = TOOL + np.array([0.8, 0.6, 0.0]) * ROD.grasp_distance_m
    obj = _rod(world, hand0)
    robot_marker, human_marker = obj.markers()
    np.testing.assert_allclose(robot_marker, TOOL, atol=1e-9)
    np.testing.assert_allclose(human_marker, hand0, atol=1e-9)
    assert np.linalg.norm(human_marker - robot_marker) == pytest.approx(ROD.grasp_distance_m)
    np.testing.assert_allclose(obj.hand.state()[0], hand0, atol=1e-9)
    yaw = pb.getEulerFromQuaternion(obj.hand.state()[1])[2]
    assert yaw == pytest.approx(0.3, abs=1e-6)
    _mean_force(world, obj, 500)
    robot_marker, human_marker = obj.markers()  # still there after settling under gravity
    np.testing.assert_allclose(robot_marker, TOOL, atol=1e-3)
    np.testing.assert_allclose(human_marker, hand0, atol=5e-3)


def test_rod_static_weight_on_tool(world):
    obj = _rod(world, TOOL + np.array([1.0, 0.0, 0.0]))
    f0 = _mean_force(world, obj, 500)
    # the free hand hangs on the rod: the tool carries rod and hand
    np.testing.assert_allclose(f0, [0.0, 0.0, -(ROD.mass_kg + 1.0) * G], atol=0.05)


@pytest.mark.parametrize("force", [(10.0, 0.0, 0.0), (0.0, -20.0, 5.0), (-30.0, 10.0, 0.0)])
def test_rod_transmits_hand_force_to_tool(world, force):
    force = np.array(force)
    obj = _rod(world, TOOL + np.array([0.8, 0.6, 0.0]))
    f0 = _mean_force(world, obj, 500)
    f = _mean_force(world, obj, 800, lambda: obj.hand.push(force, np.zeros(3))) - f0
    np.testing.assert_allclose(f, force, atol=0.05 * np.linalg.norm(force))
    assert f @ force / (np.linalg.norm(f) * np.linalg.norm(force)) > 0.999


# --- on the real robot -----------------------------------------------------------------------


@pytest.mark.parametrize("cfg", [ROD, ROPE], ids=["rod", "rope"])
def test_objects_attach_at_the_robot_tool(world, cfg):
    robot = SimRobot(world.client, default_configuration())
    tool, R, _, _ = robot.tool_state()
    axis = R[:, 2].copy()
    axis[2] = 0.0
    axis /= np.linalg.norm(axis)
    hand0 = tool + axis * cfg.grasp_distance_m
    obj = build_object(world.client, cfg, robot.attach_point(), tool, hand0, 0.0, 1.0)
    robot_marker, human_marker = obj.markers()
    np.testing.assert_allclose(robot_marker, tool, atol=1e-6)
    np.testing.assert_allclose(human_marker, hand0, atol=1e-6)
    # hold the hand up (its weight carried), the robot holds its pose: the grasp stays at the tool
    weight = np.array([0.0, 0.0, 1.0 * G])
    for _ in range(300):
        robot.command(np.zeros(len(robot.joints)))
        robot.servo(world.dt)
        obj.hand.push(weight, np.zeros(3))
        obj.apply_forces()
        world.step()
    tool_now = robot.tool_state()[0]
    np.testing.assert_allclose(obj.markers()[0], tool_now, atol=5e-3)
    if cfg.kind == "rigid_rod":  # the rod holds the hand at the grasp distance from the tool
        assert np.linalg.norm(obj.hand.state()[0] - tool_now) == pytest.approx(cfg.grasp_distance_m, abs=5e-3)
    else:  # the rope hand, held up, stays in place within the slack
        assert np.linalg.norm(obj.hand.state()[0] - hand0) < 0.02 + HAND_RADIUS_M
