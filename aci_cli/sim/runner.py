"""The closed loop of one co-carry: world, robot, object and partner in PyBullet; sensors; the controller.

Per control step: read the robot, the F/T force and the MoCap sample; run the
Collaborative Interface and the Whole-Body Controller (plain measurements in, joint
velocities out); apply the safety monitors; advance the partner's script; step the
physics ``sim.substeps`` times with the partner's arm force applied at every step.

Before t = 0 the grasp settles for ``sim.settle_s`` with the robot holding its pose; then
the F/T sensor is tared and the partner learns the load it holds.
"""

from __future__ import annotations

import time
from collections.abc import Callable

import numpy as np
import pandas as pd

from ..config import RecordedMotion, Scenario
from ..control.interface import CollaborativeInterface, InterfaceOutput
from ..control.rotation import BodyYaw, yaw_of
from ..control.wbc import WholeBodyController
from ..robot.kairos import N_BASE, default_configuration
from .human import Partner
from .motion import MotionSource, RecordedSource, ScriptedSource, yaw_matrix
from .objects import SimObject, build_object, needs_deformable_world
from .result import MOCAP_COLUMNS, TIMESERIES_COLUMNS, RunResult
from .robot import SimRobot
from .sensors import FTSensor, MoCap
from .world import World

TAIL_S = 1.0  # simulated time kept after the script completes
STOP_RESUME_FRACTION = 0.8  # a protective stop ends when the force is below this fraction of the limit ...
STOP_RESUME_HOLD_S = 0.5  # ... for this long
FAR_AWAY_M = 50.0  # a body this far from the origin has flown off
PARTNER_STREAM = 1  # seeds the partner's wander with (sim.seed, PARTNER_STREAM)
COLUMN = {name: i for i, name in enumerate(TIMESERIES_COLUMNS)}


class SimulationError(RuntimeError):
    """The simulation itself went wrong (NaN, a body flying off)."""


class Scene:
    """The built world: robot at the origin facing +x, the object from the tool to the partner's hand."""

    def __init__(self, scenario: Scenario, gui: bool = False):
        self.scenario = scenario
        sim = scenario.sim
        self.world = World(sim.physics_hz, gui=gui, deformable=needs_deformable_world(scenario.object))
        client = self.world.client
        self.robot = SimRobot(client, default_configuration())
        tool_pos, tool_rot, _, _ = self.robot.tool_state()
        axis = tool_rot[:, 2].copy()
        axis[2] = 0.0
        axis /= np.linalg.norm(axis)
        hand_pos0 = tool_pos + axis * scenario.object.grasp_distance_m
        torso_yaw0 = float(np.arctan2(-axis[1], -axis[0]))  # the partner faces the robot
        torso_pos0 = hand_pos0 - yaw_matrix(torso_yaw0) @ np.array(scenario.human.torso_to_hand_m)
        self.motion = self._motion_source(torso_pos0, torso_yaw0, hand_pos0)
        start = self.motion.at(0.0)
        self.object: SimObject = build_object(
            client,
            scenario.object,
            self.robot.attach_point(),
            tool_pos,
            start.hand_pos,
            start.hand_yaw,
            scenario.human.hand_mass_kg,
        )
        # The partner's own random stream: the sensors' draws stay those of sim.seed alone.
        partner_rng = np.random.default_rng((scenario.sim.seed, PARTNER_STREAM))
        self.partner = Partner(scenario.human, self.motion, self.object.hand, partner_rng)

    def _motion_source(self, torso_pos0, torso_yaw0, hand_pos0) -> MotionSource:
        motion = self.scenario.human.motion
        if isinstance(motion, RecordedMotion):
            return RecordedSource(motion, hand_pos0)
        return ScriptedSource(motion, torso_pos0, torso_yaw0, np.array(self.scenario.human.torso_to_hand_m))

    def step_physics(self) -> None:
        h = self.world.dt
        for _ in range(self.scenario.sim.substeps):
            self.robot.servo(h)
            self.partner.apply_forces()
            self.object.apply_forces()
            self.world.step()

    def check(self, t: float) -> None:
        """Raise SimulationError when a state is not finite or a body has flown off."""
        q, qd = self.robot.joint_state()
        hand, _, hand_v, _ = self.partner.hand_state()
        bodies = self.object.positions()
        for name, value in (
            ("robot joint positions", q),
            ("robot joint velocities", qd),
            ("hand", hand),
            ("object", bodies),
        ):
            if not np.isfinite(value).all():
                raise SimulationError(f"t={t:.3f} s: {name} became NaN or infinite")
        if np.max(np.abs(bodies)) > FAR_AWAY_M or np.max(np.abs(hand)) > FAR_AWAY_M:
            raise SimulationError(f"t={t:.3f} s: a body flew off (more than {FAR_AWAY_M} m from the origin)")
        if np.linalg.norm(hand_v) > 20.0:
            raise SimulationError(
                f"t={t:.3f} s: the partner's hand exploded (speed {np.linalg.norm(hand_v):.1f} m/s)"
            )

    def close(self) -> None:
        self.world.close()


def _settle(scene: Scene, steps: int) -> tuple[np.ndarray, np.ndarray]:
    """Hold the robot (its joint servos at rest) while the grasp settles; return the mean raw F/T
    force and arm force over the second half."""
    zero = np.zeros(len(scene.robot.joints))
    raw, arm = [], []
    for k in range(steps):
        scene.robot.command(zero)
        scene.step_physics()
        if k >= steps // 2:
            raw.append(scene.object.force_on_tool())
            arm.append(scene.partner.force)
    if not raw:
        return scene.object.force_on_tool(), scene.partner.force.copy()
    return np.mean(raw, axis=0), np.mean(arm, axis=0)


def _limit_base(qdot: np.ndarray, base_speed: float, yaw_rate: float) -> np.ndarray:
    """The safety monitor's base limits: planar speed and yaw rate."""
    speed = float(np.hypot(qdot[0], qdot[1]))
    if speed > base_speed:
        qdot[:2] *= base_speed / speed
    qdot[2] = float(np.clip(qdot[2], -yaw_rate, yaw_rate))
    return qdot


def _rotation_event(
    t: float, out: InterfaceOutput, tool_pos: np.ndarray, tool_rot: np.ndarray
) -> dict | None:
    """The ``rotation_detected`` / ``rotation_end`` event of this step, if any (see RunResult)."""
    if out.rotation_detected:
        T = out.T_r_des
        return {"t": t, "kind": "rotation_detected", "torso_yaw": out.theta_t_w,
                "target_pos": T[:3, 3].tolist(), "target_yaw": yaw_of(T[:3, :3])}
    if out.rotation_ended:
        T = out.T_r_des
        cos = (np.trace(T[:3, :3].T @ tool_rot) - 1.0) / 2.0
        return {"t": t, "kind": "rotation_end", "error_m": float(np.linalg.norm(tool_pos - T[:3, 3])),
                "error_rad": float(np.arccos(np.clip(cos, -1.0, 1.0)))}
    return None


def _segment_event(t: float, kind: str, segment: int, motion: MotionSource) -> dict:
    return {
        "t": t,
        "kind": kind,
        "segment": segment,
        "name": motion.segment_names[segment],
        "interval": motion.segment_intervals[segment],
    }


FrameHook = Callable[[float, Scene], None]


def run(
    scenario: Scenario,
    *,
    gui: bool = False,
    progress: Callable[[float], None] | None = None,
    frame: FrameHook | None = None,
) -> RunResult:
    """Simulate one co-carry; a SimulationError ends the run with ``RunResult.failure`` set.

    ``frame(t, scene)``, when given, is called at the start of each control step (for a video).
    A carried load that falls (``SimObject.load_lost``) ends the run with a ``load_dropped`` event.
    """
    sim = scenario.sim
    dt = 1.0 / sim.control_hz
    rng = np.random.default_rng(sim.seed)
    wall0 = time.perf_counter()
    scene = Scene(scenario, gui=gui)
    try:
        wbc = WholeBodyController(scenario.controller.wbc, dt)
        load_raw, load_arm = _settle(scene, round(sim.settle_s * sim.control_hz))
        tool_pos, tool_rot, _, _ = scene.robot.tool_state()
        ft = FTSensor(scenario.sensors.ft, dt, rng)
        ft.tare(load_raw, tool_rot)
        mocap = MoCap(scenario.sensors.mocap, rng)
        robot_marker, human_marker = scene.object.markers()
        scene.partner.begin(robot_marker, human_marker, load_arm)
        interface = CollaborativeInterface(scenario.controller, dt, tool_pos, tool_rot)
        return _loop(scene, scenario, wbc, interface, ft, mocap, progress, frame, wall0)
    finally:
        scene.close()


def _loop(
    scene: Scene,
    scenario: Scenario,
    wbc: WholeBodyController,
    interface: CollaborativeInterface,
    ft: FTSensor,
    mocap: MoCap,
    progress,
    frame: FrameHook | None,
    wall0: float,
) -> RunResult:
    sim, safety = scenario.sim, scenario.safety
    dt = 1.0 / sim.control_hz
    n_steps = round(sim.duration_s * sim.control_hz)
    log = np.full((n_steps, len(TIMESERIES_COLUMNS)), np.nan)
    events: list[dict] = []
    motion, partner, robot, obj = scene.motion, scene.partner, scene.robot, scene.object
    n_segments = len(motion.segment_names)
    prev_segment, prev_moving = -1, False
    stopped, calm_s, tail_left = False, 0.0, None
    controller_wall = physics_wall = 0.0
    failure = None
    report_every = max(1, n_steps // 100)
    k = 0
    loop0 = time.perf_counter()
    for k in range(n_steps):
        t = k * dt
        if frame is not None:
            frame(t, scene)
        q, qd = robot.joint_state()
        tool_pos, tool_rot, v_ee, _ = robot.tool_state(q, qd)
        robot_marker, human_marker = obj.markers()
        raw = obj.force_on_tool()
        f = ft.read(raw, tool_rot)
        hand_pos, hand_yaw, hand_v, _ = partner.hand_state()
        intention = partner.intention
        torso_turn = intention.turn  # of this step's markers (the partner advances below)
        sample = mocap.observe(t, intention.torso_pos, partner.torso_yaw, hand_pos, hand_yaw, hand_v)
        body = BodyYaw(sample.torso_pos, sample.torso_yaw, sample.hand_yaw, sample.torso_yaw_rate)

        tic = time.perf_counter()
        out = interface.step(f, sample.v_h, body)
        qdot = wbc.step(q, out.x_d_pos, out.x_d_rot, out.xdot_d)
        toc = time.perf_counter()
        controller_wall += toc - tic

        force_n = float(np.linalg.norm(raw))
        if not stopped and force_n > safety.max_wrist_force_n:
            stopped, calm_s = True, 0.0
            events.append({"t": t, "kind": "protective_stop", "force_n": force_n})
        elif stopped:
            calm_s = calm_s + dt if force_n < STOP_RESUME_FRACTION * safety.max_wrist_force_n else 0.0
            if calm_s >= STOP_RESUME_HOLD_S:
                stopped = False
                events.append({"t": t, "kind": "protective_stop_end"})
        if stopped:
            qdot = np.zeros_like(qdot)
            interface.reset(tool_pos, tool_rot)  # resume from where the stop held the tool
        robot.command(_limit_base(qdot, safety.base_speed_mps, safety.base_yaw_rate_rad_s), q)
        rotation_event = _rotation_event(t, out, tool_pos, tool_rot)
        if rotation_event is not None:
            events.append(rotation_event)

        intention = partner.advance(dt, robot_marker, human_marker)
        segment, moving = intention.segment, intention.moving
        if moving and (not prev_moving or segment != prev_segment):
            events.append(_segment_event(t, "segment_start", segment, motion))
        if prev_moving and (not moving or segment != prev_segment):
            events.append(_segment_event(t, "segment_end", prev_segment, motion))
        if segment >= n_segments and tail_left is None:
            events.append({"t": t, "kind": "script_complete"})
            tail_left = round(TAIL_S / dt)
        elif partner.gave_up and tail_left is None:
            events.append({"t": t, "kind": "partner_gave_up", "segment": segment})
            tail_left = round(TAIL_S / dt)
        prev_segment, prev_moving = segment, moving
        label = motion.segment_intervals[segment] if 0 <= segment < n_segments else None

        row = log[k]
        row[COLUMN["t"]] = t
        row[COLUMN["alpha"]], row[COLUMN["zeta"]] = out.alpha, out.zeta
        row[COLUMN["theta_h_t"] : COLUMN["theta_t_w_dot"] + 1] = (
            out.theta_h_t, out.theta_h_w, out.theta_t_w, out.theta_t_w_dot
        )
        row[COLUMN["v_ee_x"] : COLUMN["v_ee_z"] + 1] = v_ee
        row[COLUMN["v_adm_x"] : COLUMN["v_adm_z"] + 1] = out.v_adm
        row[COLUMN["v_h_x"] : COLUMN["v_h_z"] + 1] = sample.v_h
        row[COLUMN["v_trans_x"] : COLUMN["v_trans_z"] + 1] = out.v_trans
        row[COLUMN["f_x"] : COLUMN["f_z"] + 1] = f
        row[COLUMN["base_x"] : COLUMN["base_yaw"] + 1] = q[:N_BASE]
        row[COLUMN["tool_x"] : COLUMN["tool_z"] + 1] = tool_pos
        row[COLUMN["x_d_x"] : COLUMN["x_d_z"] + 1] = out.x_d_pos
        row[COLUMN["hand_x"] : COLUMN["hand_z"] + 1] = hand_pos
        row[COLUMN["hand_vx"] : COLUMN["hand_vz"] + 1] = hand_v
        row[COLUMN["robot_marker_x"] : COLUMN["robot_marker_z"] + 1] = robot_marker
        row[COLUMN["human_marker_x"] : COLUMN["human_marker_z"] + 1] = human_marker
        row[COLUMN["human_force_n"]] = float(np.linalg.norm(partner.force))
        row[COLUMN["progress_m"]] = partner.tau
        row[COLUMN["torso_turn"]] = torso_turn
        row[COLUMN["segment"]] = segment
        row[COLUMN["interval"]] = label if label is not None else 0
        row[COLUMN["moving"]] = float(moving)
        row[COLUMN["partner_still"]] = float(out.partner_still)
        row[COLUMN["protective_stop"]] = float(stopped)
        row[COLUMN["controller_ms"]] = (toc - tic) * 1e3

        tic = time.perf_counter()
        scene.step_physics()
        physics_wall += time.perf_counter() - tic
        if k % 25 == 0:
            try:
                scene.check(t)
            except SimulationError as exc:
                failure = str(exc)
                events.append({"t": t, "kind": "failure", "message": failure})
                break
            lost = obj.load_lost()
            if lost is not None:
                events.append({"t": t, "kind": "load_dropped", "message": lost})
                break
        if progress is not None and k % report_every == 0:
            progress(k / n_steps)
        if tail_left is not None:
            tail_left -= 1
            if tail_left <= 0:
                break
    loop_wall = time.perf_counter() - loop0
    if progress is not None:
        progress(1.0)
    rows = log[: k + 1]
    timeseries = pd.DataFrame(rows, columns=list(TIMESERIES_COLUMNS))
    for name in ("segment", "interval", "moving", "partner_still", "protective_stop"):
        timeseries[name] = timeseries[name].fillna(0).astype(int)
    return RunResult(
        timeseries=timeseries,
        mocap=pd.DataFrame(mocap.log, columns=list(MOCAP_COLUMNS)),
        events=events,
        segment_names=list(motion.segment_names),
        segment_intervals=list(motion.segment_intervals),
        sim_s=float(rows[-1, COLUMN["t"]] + dt) if len(rows) else 0.0,
        wall_s=time.perf_counter() - wall0,
        loop_wall_s=loop_wall,
        physics_wall_s=physics_wall,
        controller_wall_s=controller_wall,
        failure=failure,
    )


def run_physics_only(scenario: Scenario, sim_s: float) -> float:
    """Wall seconds to step the same world for ``sim_s`` with no controller: the engine's own limit."""
    scene = Scene(scenario)
    try:
        n = round(sim_s * scenario.sim.control_hz)
        tic = time.perf_counter()
        for _ in range(n):
            scene.step_physics()
        return time.perf_counter() - tic
    finally:
        scene.close()
