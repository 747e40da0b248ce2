"""The simulated Kairos: its tool state (pinocchio at the joint state) against PyBullet's own link state."""

import numpy as np
import pybullet as pb
import pytest

from aci_cli.robot.kairos import TOOL_FRAME, default_configuration, load_pinocchio
from aci_cli.sim.robot import MAX_SERVO_LAG, SimRobot
from aci_cli.sim.world import World

TOL = 1e-6  # PyBullet keeps its URDF link frames in single precision (measured: 1.2e-7)


def pybullet_tool_state(robot: SimRobot) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Tool pose and twist from PyBullet's wrist link state and the fixed wrist-to-tool placement."""
    model = load_pinocchio()
    placement = model.frames[model.getFrameId(TOOL_FRAME)].placement
    state = robot.wrist_link_state()
    R_w = np.array(pb.getMatrixFromQuaternion(state[5])).reshape(3, 3)
    p = np.array(state[4]) + R_w @ placement.translation
    omega = np.array(state[7])
    v = np.array(state[6]) + np.cross(omega, p - np.array(state[0]))  # state[6] is at the link's CoM
    return p, R_w @ placement.rotation, v, omega


def test_tool_state_is_pybullets_link_state():
    with World(1000.0) as world:
        robot = SimRobot(world.client, default_configuration())
        qdot = np.array([0.2, -0.1, 0.3, 0.4, -0.3, 0.5, -0.6, 0.4, 0.7])
        for k in range(300):
            robot.command(qdot * np.cos(0.02 * k))
            for _ in range(2):
                robot.servo(world.dt)
                world.step()
            if k % 50 == 49:
                q, qd = robot.joint_state()
                assert np.abs(qd).max() > 0.05  # moving, so the twist is tested too
                for mine, theirs in zip(robot.tool_state(q, qd), pybullet_tool_state(robot), strict=True):
                    np.testing.assert_allclose(mine, theirs, rtol=0, atol=TOL)
                # Reading the joint state itself gives the same.
                np.testing.assert_array_equal(robot.tool_state()[0], robot.tool_state(q, qd)[0])


@pytest.mark.parametrize("substeps", [2, 4])
def test_a_commanded_velocity_is_held_over_the_control_period(substeps):
    """Like speedj: no ripple at the control rate, whatever the number of physics steps per period
    (a servo reference set once per period to its end point gave 4 % to 22 % ripple)."""
    with World(1000.0) as world:
        robot = SimRobot(world.client, default_configuration())
        qdot = np.array([0.15, -0.1, 0.2, 0.3, -0.3, 0.4, -0.5, 0.4, 0.6])
        velocities = []
        for k in range(400 // substeps):
            robot.command(qdot)
            for _ in range(substeps):
                robot.servo(world.dt)
                world.step()
                if k >= 200 // substeps:
                    velocities.append(robot.joint_state()[1])
        velocities = np.array(velocities)
        np.testing.assert_allclose(velocities.mean(axis=0), qdot, rtol=1e-3)
        assert (velocities.std(axis=0) / np.abs(qdot)).max() < 1e-3


def test_a_blocked_joint_does_not_wind_up():
    """The reference is pulled back to within MAX_SERVO_LAG of the joint at each command."""
    with World(1000.0) as world:
        robot = SimRobot(world.client, default_configuration())
        robot.q_ref = robot.q_ref + 1.0  # as if the joints had been held back for a long time
        q, _ = robot.joint_state()
        robot.command(np.zeros(len(robot.joints)), q)
        assert np.abs(robot.q_ref - q).max() == pytest.approx(MAX_SERVO_LAG)


def _moving_robot(world: World, brake_torque_factor: float = 2.0) -> SimRobot:
    robot = SimRobot(world.client, default_configuration(), brake_torque_factor)
    qdot = np.array([0.2, -0.1, 0.3, 0.4, -0.3, 0.5, -0.6, 0.4, 0.7])
    for _ in range(100):
        robot.command(qdot)
        for _ in range(2):
            robot.servo(world.dt)
            world.step()
    return robot


def _push_wrist(world: World, robot: SimRobot, force: list[float], steps: int, at=(0.0, 0.0, 0.0)) -> list:
    """A constant force on the wrist link (at ``at`` in its frame); the joint positions after each step."""
    qs = []
    for _ in range(steps):
        robot.command(np.full(len(robot.joints), 0.5))  # commands are ignored while braked
        for _ in range(2):
            robot.servo(world.dt)
            pb.applyExternalForce(robot.body, robot.wrist_link, force, list(at), pb.LINK_FRAME,
                                  physicsClientId=world.client)
            world.step()
            qs.append(robot.joint_state()[0])
    return qs


def test_brakes_hold_the_joints_where_they_were_against_a_push():
    with World(1000.0) as world:
        robot = _moving_robot(world)
        robot.brake()
        held = robot.joint_state()[0]
        qs = _push_wrist(world, robot, [0.0, 0.0, 100.0], 500)
        assert np.abs(np.array(qs[100:]) - held).max() < 1e-3  # stopped within a few steps, and holds
        robot.release_brakes()
        assert not robot.braked and np.abs(robot.q_ref - robot.joint_state()[0]).max() < 1e-12


def test_a_brake_pushed_beyond_its_clutch_slips_and_does_not_spring_back():
    with World(1000.0) as world:
        robot = _moving_robot(world, brake_torque_factor=0.5)  # holds the arm's weight, gives way at 28 N m
        robot.brake()
        held = robot.joint_state()[0]
        qs = _push_wrist(world, robot, [0.0, 200.0, 0.0], 300, at=(0.0, 0.0, 0.3))
        slipped = np.abs(qs[-1] - held).max()
        assert slipped > 0.05
        qs = _push_wrist(world, robot, [0.0, 0.0, 0.0], 300)  # the push stops: it stays where it slipped to
        assert np.abs(qs[-1] - qs[0]).max() < 5e-3  # it comes to rest ...
        assert np.abs(qs[-1] - held).max() > 0.05  # ... and not back where the brakes engaged


@pytest.mark.parametrize("floating", [True, False])
def test_a_base_on_the_ground_leaves_the_solver_one_iteration_unless_it_floats(floating):
    """The planar base cannot move along the ground's normal: a contact of its chassis with the ground
    is a row of no effective mass, whose 0/0 residual ends Bullet's iterations after the first one.
    ``float_above`` removes that contact, and the solver iterates again."""
    with World(1000.0) as world:
        robot = SimRobot(world.client, default_configuration())
        if floating:
            robot.float_above(world.ground)
        pb.setPhysicsEngineParameter(reportSolverAnalytics=1, physicsClientId=world.client)
        iterations, contacts = [], 0
        for k in range(100):
            robot.command(np.full(9, 0.2 * np.sin(0.05 * k)))
            robot.servo(world.dt)
            islands = pb.stepSimulation(physicsClientId=world.client)
            iterations += [island["numIterationsUsed"] for island in islands]
            contacts += len(pb.getContactPoints(robot.body, world.ground, physicsClientId=world.client))
        if floating:
            assert contacts == 0
            assert min(iterations) > 1
        else:
            assert contacts > 0  # the chassis rests on the ground: the case float_above is for
            assert max(iterations) == 1
