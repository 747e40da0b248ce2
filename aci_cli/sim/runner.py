"""The closed loop of one co-carry, per control step as in the paper's Fig. 2: sense, interface, WBC, safety,
act, log; then the partner decides and the physics steps.

- faults: those due now are switched on or off (``faults``; only in a run with faults);
- sense: the joint encoders (tool pose and twist by the whole-body controller's kinematics pass
  of the step), the wrist F/T force and the MoCap sample: all the controller may see (``sensors``);
- interface and WBC: plain measurements in, joint velocities out (``aci_cli.control``): the MoCap
  watchdog (is v_h usable?) and the release detector (has the partner let go? then rest) first;
- safety: the base limits and the protective stop, its brakes engaged while it holds (``safety``);
- act: the joint velocities go to the servos; the events of the step are noted (``events``);
- log: one row of the time series (``log``);
- the partner advances its script, and the physics steps ``sim.substeps`` times with the
  partner's arm force applied at every step (``scene``).

Before t = 0 the grasp settles for ``sim.settle_s`` with the robot holding its pose; then
the F/T sensor is tared and the partner learns the load it holds. Every ``CHECK_EVERY`` steps the
state is checked for NaN and the sanity bounds (``safety.SanityMonitor``): a failure ends the run.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable

import numpy as np
import pandas as pd

from ..config import Scenario
from ..control.interface import CollaborativeInterface
from ..control.mocap_watchdog import MoCapState, MoCapWatchdog
from ..control.release import ReleaseDetector, object_weight_n
from ..control.rotation import BodyYaw
from ..control.wbc import WholeBodyController
from ..robot.kairos import N_BASE, joint_limits
from .events import EventTracker
from .faults import FaultSchedule, released_grip_kg
from .log import TimeseriesLog
from .result import MOCAP_COLUMNS, RunResult
from .safety import SafetyMonitor, SanityMonitor, SimulationError, check_believable
from .scene import Scene
from .sensors import FTSensor, MoCap

TAIL_S = 1.0  # simulated time kept after the script completes
CHECK_EVERY = 25  # control steps between sanity checks (and checks for a dropped load)
PARTS = ("sense", "interface", "wbc", "safety", "log", "partner", "physics", "checks")

FrameHook = Callable[[float, Scene], None]


class _Laps:
    """The loop's wall time by part (``PARTS``), lap by lap: a lap costs one ``perf_counter`` call.
    Time charged to none of them (``skip``: the frame hook's) is kept in ``outside``."""

    __slots__ = ("seconds", "last", "outside")

    def __init__(self) -> None:
        self.seconds = dict.fromkeys(PARTS, 0.0)
        self.last = time.perf_counter()
        self.outside = 0.0

    def lap(self, part: str) -> float:
        """Charge the time since the last lap to ``part``; returns that time [s]."""
        now = time.perf_counter()
        elapsed = now - self.last
        self.seconds[part] += elapsed
        self.last = now
        return elapsed

    def skip(self) -> None:
        """The time since the last lap is not the loop's."""
        now = time.perf_counter()
        self.outside += now - self.last
        self.last = now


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


def _check(t: float, scene: Scene, wbc: WholeBodyController, sanity: SanityMonitor, raw: np.ndarray) -> None:
    robot, obj = scene.robot, scene.object
    q, qd = robot.joint_state()
    hand, _, hand_v, _ = scene.partner.hand_state(scene.hand_raw)
    bodies = obj.positions()
    check_believable(t, q, qd, hand, hand_v, bodies)
    # The kinematics pass of the next step, which senses this same state: it reuses it.
    v_tool = wbc.tool_state(q, qd)[2]
    sanity.check(t, v_tool, wbc.tool_jacobian(q)[:3], raw, np.array(scene.hand_raw[2]), bodies)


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
        # Its inputs come from the interface's reference generator and the encoders: checked there.
        wbc = WholeBodyController(scenario.controller.wbc, dt, check_inputs=False)
        load_raw, load_arm = _settle(scene, round(sim.settle_s * sim.control_hz))
        tool_pos, tool_rot, _, _ = scene.robot.tool_state()
        ft = FTSensor(scenario.sensors.ft, dt, rng)
        ft.tare(load_raw, tool_rot)
        mocap = MoCap(scenario.sensors.mocap, rng)
        robot_marker, human_marker = scene.object.markers()
        scene.partner.begin(robot_marker, human_marker, load_arm)
        interface = CollaborativeInterface(scenario.controller, dt, tool_pos, tool_rot)
        return _loop(scene, wbc, interface, ft, mocap, progress, frame, wall0)
    finally:
        scene.close()


def _loop(
    scene: Scene,
    wbc: WholeBodyController,
    interface: CollaborativeInterface,
    ft: FTSensor,
    mocap: MoCap,
    progress: Callable[[float], None] | None,
    frame: FrameHook | None,
    wall0: float,
) -> RunResult:
    scenario = scene.scenario
    sim, ctl = scenario.sim, scenario.controller
    dt = 1.0 / sim.control_hz
    n_steps = round(sim.duration_s * sim.control_hz)
    log = TimeseriesLog(n_steps)
    events = EventTracker(scene.motion)
    safety = SafetyMonitor(scenario.safety, dt, events.add)
    sanity = SanityMonitor(scenario.safety.sanity, joint_limits()[2], CHECK_EVERY * dt)
    partner, robot, obj = scene.partner, scene.robot, scene.object
    watchdog = MoCapWatchdog(ctl.mocap_timeout_s, interface.window.window_s,
                             ctl.mocap_max_hand_speed_mps, events.add)
    travel = scenario.object.grasp_travel_m(scenario.human.arm.max_force_n)
    release = ReleaseDetector(ctl.release, dt, travel, object_weight_n(scenario.object.carried_mass_kg),
                              ft.offset, events.add)
    faults = None
    if scenario.faults:
        grip = released_grip_kg(scenario.object, sim.physics_hz, scenario.human.hand_mass_kg)
        faults = FaultSchedule(scenario.faults, ft, mocap, partner, obj, grip, events.add, events.finish)
    failure = None
    tail_left = round(TAIL_S / dt)
    report_every = max(1, n_steps // 100)
    last_sample = body = None
    loop0 = time.perf_counter()
    laps = _Laps()
    for k in range(n_steps):
        t = k * dt
        if frame is not None:
            frame(t, scene)
            laps.skip()  # a video's frame or a benchmark's baseline is not the loop's time
        if faults is not None:
            faults.step(t)
        # sense
        q, qd = robot.joint_state()
        tool_pos, tool_rot, v_ee, _ = wbc.tool_state(q, qd)  # the WBC's kinematics pass of this step
        robot_marker, human_marker = obj.markers(scene.hand_raw)
        raw = obj.force_on_tool()
        f = ft.read(raw, tool_rot)
        hand_pos, hand_yaw, hand_v, _ = partner.hand_state(scene.hand_raw)
        intention = partner.intention
        sample = mocap.observe(t, intention.torso_pos, partner.torso_yaw, hand_pos, hand_yaw, hand_v)
        if sample is not last_sample:  # a new MoCap sample (60 Hz): its body yaws, checked once
            last_sample = sample
            body = BodyYaw(sample.torso_pos, sample.torso_yaw, sample.hand_yaw, sample.torso_yaw_rate)
        laps.lap("sense")

        # interface and WBC: is v_h usable, has the partner let go (then rest)
        state = watchdog.step(t, sample.t, sample.hand_pos)
        if watchdog.missed is not None:
            interface.catch_up(*watchdog.missed)
            watchdog.missed = None
        hand_seen = sample.hand_pos if state is MoCapState.OK else None
        if release.step(t, tool_pos, tool_rot, hand_seen, f) and not interface.holding:
            interface.hold()
        out = interface.step(f, sample.v_h, body, state, t=t, v_ee=v_ee)
        controller_s = laps.lap("interface")
        qdot = wbc.step(q, out.x_d_pos, out.x_d_rot, out.xdot_d)
        controller_s += laps.lap("wbc")

        # safety and act
        qdot = safety.step(t, qdot, math.sqrt(raw.dot(raw)))
        if safety.stopped:
            interface.reset(tool_pos, tool_rot)  # resume from where the stop held the tool
            if not robot.braked:
                robot.brake()
        elif robot.braked:
            robot.release_brakes()
        robot.command(qdot, q)
        events.rotation(t, out, tool_pos, tool_rot)
        laps.lap("safety")

        # log (the markers and the torso turn of this step: the partner advances below)
        log.write(
            k, t=t, alpha=out.alpha, zeta=out.zeta, theta_h_t=out.theta_h_t, theta_h_w=out.theta_h_w,
            theta_t_w=out.theta_t_w, theta_t_w_dot=out.theta_t_w_dot, v_ee=v_ee, v_adm=out.v_adm,
            v_h=sample.v_h, v_trans=out.v_trans, f=f, base=q[:N_BASE], tool=tool_pos, x_d=out.x_d_pos,
            hand=hand_pos, hand_v=hand_v, robot_marker=robot_marker, human_marker=human_marker,
            human_force_n=partner.force_n, torso_turn=intention.turn,
            partner_still=float(out.partner_still), protective_stop=float(safety.stopped),
            mocap_usable=float(out.mocap_usable), controller_ms=controller_s * 1e3,
        )
        laps.lap("log")

        # the partner's decision, then physics
        intention = partner.advance(dt, robot_marker, human_marker, hand_pos)
        events.partner(t, intention, partner.gave_up, partner.released is not None)
        label = events.interval(intention.segment)
        log.write(k, progress_m=partner.tau, segment=intention.segment,
                  interval=label if label is not None else 0, moving=float(intention.moving))
        laps.lap("partner")
        scene.step_physics()
        laps.lap("physics")
        if k % CHECK_EVERY == 0:
            try:
                _check(t, scene, wbc, sanity, raw)
            except SimulationError as exc:
                failure = str(exc)
                events.add(t, "failure", message=failure, what=exc.what)
                break
            lost = obj.load_lost()
            if lost is not None:
                events.add(t, "load_dropped", message=lost)
                break
        if progress is not None and k % report_every == 0:
            progress(k / n_steps)
        laps.lap("checks")
        if events.finished:
            tail_left -= 1
            if tail_left <= 0:
                break
    loop_wall = time.perf_counter() - loop0 - laps.outside
    if progress is not None:
        progress(1.0)
    timeseries = log.frame()
    return RunResult(
        timeseries=timeseries,
        mocap=pd.DataFrame(mocap.log, columns=list(MOCAP_COLUMNS)),
        events=events.events,
        segment_names=list(scene.motion.segment_names),
        segment_intervals=list(scene.motion.segment_intervals),
        sim_s=float(timeseries["t"].iloc[-1] + dt) if len(timeseries) else 0.0,
        wall_s=time.perf_counter() - wall0,
        loop_wall_s=loop_wall,
        hook_wall_s=laps.outside,
        part_wall_s=laps.seconds,
        failure=failure,
    )


class PhysicsBaseline:
    """The same world stepped with no controller: the engine's own limit, the loop's baseline.

    ``step(n)`` steps it ``n`` control periods (``Scene.step_physics``: the servos holding, the
    partner's arm and the object's springs acting) and adds their wall time to ``wall_s``.
    """

    def __init__(self, scenario: Scenario):
        self.scene = Scene(scenario)
        self.steps = 0
        self.wall_s = 0.0

    def step(self, n: int) -> None:
        tic = time.perf_counter()
        for _ in range(n):
            self.scene.step_physics()
        self.wall_s += time.perf_counter() - tic
        self.steps += n

    def close(self) -> None:
        self.scene.close()
