"""The tracking term of Eq. 1 as a mink task: its error, Jacobian and QP objective."""

from __future__ import annotations

import mink
import numpy as np
import pinocchio as pin
import pytest
from mink.exceptions import TargetNotSet, TaskDefinitionError

from aci_cli.control.tracking_task import TwistTrackingTask
from aci_cli.robot import kairos

DT = 1.0 / 500.0
K = np.array([2.0, 3.0, 4.0, 5.0, 6.0, 7.0])
COST = np.array([1.0, 2.0, 3.0, 0.5, 0.25, 0.125])
Q = np.array([0.3, -0.2, 0.4, 0.1, -1.2, 1.5, -1.9, -1.57, 0.2])


@pytest.fixture()
def setup() -> tuple[TwistTrackingTask, mink.Configuration]:
    model = kairos.load_mujoco()
    configuration = mink.Configuration(model)
    configuration.update(Q)
    return TwistTrackingTask(model, kairos.TOOL_FRAME, K=K, cost=COST, dt=DT), configuration


def _reference(configuration: mink.Configuration, task: TwistTrackingTask):
    data = configuration.data
    pos = data.xpos[task.body_id] + np.array([0.01, -0.02, 0.03])
    rot = pin.exp3(np.array([0.02, -0.01, 0.05])) @ data.xmat[task.body_id].reshape(3, 3)
    return pos, rot, np.array([0.1, 0.0, -0.05, 0.0, 0.2, 0.1])


def test_error_is_minus_dt_times_feedforward_plus_pose_feedback(setup):
    task, configuration = setup
    pos, rot, twist = _reference(configuration, task)
    task.set_reference(pos, rot, twist)
    data = configuration.data
    pose_error = np.concatenate([pos - data.xpos[task.body_id],
                                 pin.log3(rot @ data.xmat[task.body_id].reshape(3, 3).T)])
    np.testing.assert_allclose(task.compute_error(configuration), -DT * (twist + K * pose_error), atol=1e-15)
    np.testing.assert_allclose(task.last_pose_error, pose_error, atol=1e-15)


def test_qp_objective_is_mink_tasks_own_arithmetic(setup):
    """(H, c) as mink's generic Task assembles them from the same error and Jacobian."""
    task, configuration = setup
    task.set_reference(*_reference(configuration, task))
    expected = mink.Task._assemble_qp(
        task, task.compute_error(configuration), task.compute_jacobian(configuration).copy(), np.eye(9)
    )
    H, c = task.compute_qp_objective(configuration)
    np.testing.assert_allclose(H, expected.H, rtol=1e-14, atol=1e-18)
    np.testing.assert_allclose(c, expected.c, rtol=1e-14, atol=1e-18)
    np.testing.assert_allclose(task.weighted_jacobian, COST[:, None] * task.compute_jacobian(configuration))
    assert task.compute_qp_residual(configuration) is None  # mink then takes (H, c) as they are


def test_build_ik_adds_its_damping_to_this_objective(setup):
    task, configuration = setup
    task.set_reference(*_reference(configuration, task))
    H, c = task.compute_qp_objective(configuration)
    problem = mink.build_ik(configuration, [task], DT, damping=0.3, limits=[])
    np.testing.assert_array_equal(problem.P, H + 0.3 * np.eye(9))
    np.testing.assert_array_equal(problem.q, c)


def test_no_reference_and_bad_definitions_are_refused(setup):
    task, configuration = setup
    with pytest.raises(TargetNotSet):
        task.compute_error(configuration)
    model = kairos.load_mujoco()
    with pytest.raises(TaskDefinitionError, match="not in the model"):
        TwistTrackingTask(model, "no_such_body", K=K, cost=COST, dt=DT)
    with pytest.raises(TaskDefinitionError, match="K must be six"):
        TwistTrackingTask(model, kairos.TOOL_FRAME, K=-K, cost=COST, dt=DT)
