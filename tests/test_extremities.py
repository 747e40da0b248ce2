"""The extremities experiment (Section V), from real closed-loop runs of the two scenarios.

The paper's outcomes must come out of the simulation: a haptic controller follows a rigid
rod but not a slack rope, a motion mirror follows the rope but not the rod, and ACI follows
both, with alpha near 0 on the rod and near 1 on the rope.
"""

from functools import cache
from pathlib import Path

import numpy as np
from conftest import alarms

from aci_cli.analysis.metrics import compute_metrics
from aci_cli.config import load
from aci_cli.sim.runner import _settle, run
from aci_cli.sim.scene import Scene

SCENARIOS = Path(__file__).resolve().parents[1] / "scenarios"


@cache
def outcome(scenario: str, controller: str, *overrides: str) -> dict:
    sc = load(SCENARIOS / f"extremities_{scenario}.yaml", [f"controller.kind={controller}", *overrides])
    result = run(sc)
    assert result.failure is None, result.failure
    assert alarms(result.events) == []
    metrics = compute_metrics(result, sc)
    tool = result.timeseries[["tool_x", "tool_y", "tool_z"]].to_numpy()
    metrics["travel_m"] = float(np.max(np.linalg.norm(tool - tool[0], axis=1)))
    metrics["partner_force_max_n"] = float(result.timeseries["human_force_n"].max())
    metrics["straining_force_n"] = sc.human.arm.stiffness_n_m * sc.human.hand_lag_tolerance_m
    return metrics


def test_rigid_rod_admittance_completes():
    m = outcome("rigid_rod", "admittance")
    assert m["completed"]
    assert m["travel_m"] > 0.4


def test_rigid_rod_admittance_does_not_depend_on_the_control_rate():
    """At 250 Hz as at 500 Hz: the same completion and forces (a servo that rippled at the control
    rate took 41 s instead of 31 s at 250 Hz, with a 1 Hz oscillation of 53 N peak)."""
    m500 = outcome("rigid_rod", "admittance")
    m250 = outcome("rigid_rod", "admittance", "sim.control_hz=250")
    assert m250["completed"]
    assert abs(m250["completion_time_s"] - m500["completion_time_s"]) < 0.02 * m500["completion_time_s"]
    assert abs(m250["peak_force_n"] - m500["peak_force_n"]) < 0.2 * m500["peak_force_n"]
    assert abs(m250["mean_force_n"] - m500["mean_force_n"]) < 0.2 * m500["mean_force_n"]


def test_rigid_rod_teleop_fails_with_the_partner_straining():
    """The robot stands still while the partner pulls until the script stalls at its lag tolerance."""
    m = outcome("rigid_rod", "teleop")
    assert not m["completed"]
    assert m["travel_m"] < 0.05
    assert m["partner_force_max_n"] > m["straining_force_n"]


def test_rigid_rod_aci_completes_as_admittance():
    m = outcome("rigid_rod", "aci")
    assert m["completed"]
    assert m["alpha_mean"] < 0.15


def test_rope_admittance_does_not_complete():
    m = outcome("rope", "admittance")
    assert not m["completed"]
    assert m["travel_m"] < 0.05  # the robot barely moves: the slack rope gives no haptic cue


def test_rope_teleop_completes():
    assert outcome("rope", "teleop")["completed"]


def test_rope_aci_completes_as_teleop():
    m = outcome("rope", "aci")
    assert m["completed"]
    assert m["alpha_mean"] > 0.8


def test_a_nearly_taut_rope_is_followed_when_pulled_and_never_pushes():
    """Admittance with 2 cm of slack: the partner's pull along x reaches the robot through the taut
    rope, which hardly stretches. Walking back, the rope slackens: it loses the sagging tension the
    F/T was tared with, which reads as a pull back (a catenary of this rope loses ~0.5 N over the
    13 cm walked), but it never pushes: the reading stays above minus that tension, and the robot
    follows it only as the admittance follows that much force."""
    sc = load(SCENARIOS / "extremities_rope.yaml", ["controller.kind=admittance", "object.slack_m=0.02"])
    scene = Scene(sc)  # the rope's tension at the tare: the run's own settling, the force it tares
    try:
        tension_x = _settle(scene, round(sc.sim.settle_s * sc.sim.control_hz))[0][0]
    finally:
        scene.close()
    assert tension_x > 0.3  # a sagging rope pulls the tool towards the partner
    result = run(sc)
    assert result.failure is None, result.failure
    starts = {e["name"]: e["t"] for e in result.events if e["kind"] == "segment_start"}
    ends = {e["name"]: e["t"] for e in result.events if e["kind"] == "segment_end"}
    assert "x_forward" in ends  # pulled: followed
    ts = result.timeseries
    back = ts[(ts["t"] >= starts["x_back"]) & (ts["t"] <= ends.get("x_back", ts["t"].iloc[-1]))]
    assert back["f_x"].min() > -tension_x  # never a push: at most the tared tension lost
    assert back["v_ee_x"].min() > -tension_x / sc.controller.admittance.damping[0]
    grasps = ts[["robot_marker_x", "robot_marker_y", "robot_marker_z"]].to_numpy() - ts[
        ["human_marker_x", "human_marker_y", "human_marker_z"]
    ].to_numpy()
    assert np.linalg.norm(grasps, axis=1).max() < sc.object.length_m + 0.005
