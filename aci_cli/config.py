"""Scenario models (pydantic) and the loader: YAML file + configs/defaults.yaml + ``--set`` overrides.

Every key is checked: unknown keys, wrong types and out-of-range values raise
:class:`ScenarioError`, which names the file, the dotted key path and the reason.
"""

from __future__ import annotations

import copy
import math
import re
from pathlib import Path
from typing import Annotated, Any, Literal

import yaml
from pydantic import (
    BaseModel,
    ConfigDict,
    Discriminator,
    Field,
    Tag,
    ValidationError,
    field_validator,
    model_validator,
)
from pydantic import Strict as StrictInput

DEFAULTS_PATH = Path(__file__).resolve().parents[1] / "configs" / "defaults.yaml"

# Numbers are strict: an int is accepted where a float is expected, but a bool (`true`) or a
# quoted string ("1.2") is a wrong type, not silently 1.0 / 1.2.
Number = Annotated[float, StrictInput()]
Integer = Annotated[int, StrictInput()]
PositiveFloat = Annotated[float, StrictInput(), Field(gt=0.0)]
NonNegativeFloat = Annotated[float, StrictInput(), Field(ge=0.0)]
Vec3 = tuple[Number, Number, Number]
PositiveVec3 = tuple[PositiveFloat, PositiveFloat, PositiveFloat]


class ScenarioError(ValueError):
    """Bad input: which file, which key path, and why."""

    def __init__(self, file: str | Path, key: str, reason: str):
        self.file, self.key, self.reason = str(file), key, reason
        where = f"{self.file}: {key}" if key else self.file
        super().__init__(f"{where}: {reason}")


class Strict(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)


# --- objects -------------------------------------------------------------------------------------


class RigidRod(Strict):
    """An aluminium profile rigidly grasped at both ends: transmits every wrench."""

    kind: Literal["rigid_rod"]
    length_m: PositiveFloat = 1.0
    mass_kg: PositiveFloat = 1.5
    section_m: PositiveFloat = 0.04

    @property
    def grasp_distance_m(self) -> float:
        return self.length_m


class Rope(Strict):
    """A chain of links: no force while slack, pulls when taut, never pushes.

    Taut, its fibres stretch: a tension ``axial_rigidity_n / length_m`` (EA / L) times the
    stretch plus ``axial_damping_n_s_m`` times its rate, between the grasps.
    """

    kind: Literal["rope"]
    length_m: PositiveFloat = 1.3
    mass_kg: PositiveFloat = 0.3
    slack_m: NonNegativeFloat = 0.3
    links: Annotated[int, StrictInput(), Field(ge=20)] = 24
    radius_m: PositiveFloat = 0.006
    axial_rigidity_n: PositiveFloat = 50000.0  # EA of a 6 mm polyester braid: ~2.5 % stretch at 1.4 kN
    axial_damping_n_s_m: NonNegativeFloat = 100.0

    @property
    def grasp_distance_m(self) -> float:
        return self.length_m - self.slack_m

    def unstable_spring(self, physics_hz: float, hand_mass_kg: float) -> tuple[str, str] | None:
        """The taut rope's spring-damper too stiff for an explicit physics step, as (key, reason).

        It moves the partner's hand (mass m): with a = (EA/L) dt^2 / m and b = c dt / m the
        semi-implicit Euler step is stable for a < 4 - 2b; we ask a + b <= 2 as the margin.
        """
        dt = 1.0 / physics_hz
        a = self.axial_rigidity_n / self.length_m * dt**2 / hand_mass_kg
        b = self.axial_damping_n_s_m * dt / hand_mass_kg
        if a + b <= 2.0:
            return None
        return "axial_rigidity_n", (
            f"too stiff or too damped for the {physics_hz:g} Hz physics step with a {hand_mass_kg:g} kg "
            f"hand ((EA/L) dt^2/m + c dt/m = {a + b:.2f}, must be <= 2): lower it or axial_damping_n_s_m, "
            "or raise sim.physics_hz or human.hand_mass_kg"
        )

    @model_validator(mode="after")
    def _slack_shorter_than_rope(self) -> Rope:
        if self.slack_m >= self.length_m:
            raise ValueError(f"slack_m ({self.slack_m}) must be smaller than length_m ({self.length_m})")
        return self


class SoftHandGrasp(Strict):
    """The robot's compliant soft hand around the bag's end: a 6-DoF spring-damper, tool to bag."""

    stiffness_n_m: PositiveFloat
    damping_n_s_m: NonNegativeFloat
    rot_stiffness_nm_rad: PositiveFloat
    rot_damping_nms_rad: NonNegativeFloat


class Bag(Strict):
    """A bag of packing peanuts: taut (nearly rigid) when pulled along its length, soft when pushed or bent.

    Four equal segments along the length: bend joints at 1/4 and 3/4 (lateral stiffness
    ``bend_stiffness_nm_rad``; vertical bending and torsion scaled by (height/width)^2, the ratio
    of the section's second moments), and an axial joint at 1/2 that cannot extend (the fabric is
    taut at the natural length) and compresses against ``compression_stiffness_n_m`` up to
    ``max_compression_m``. The robot holds it through ``grasp``, the partner's hand rigidly.
    """

    kind: Literal["bag"]
    length_m: PositiveFloat = 0.44
    width_m: PositiveFloat = 0.095
    height_m: PositiveFloat = 0.05
    mass_kg: PositiveFloat
    bend_stiffness_nm_rad: PositiveFloat
    bend_damping_nms_rad: NonNegativeFloat
    compression_stiffness_n_m: PositiveFloat
    compression_damping_n_s_m: NonNegativeFloat
    max_compression_m: PositiveFloat
    grasp: SoftHandGrasp

    @property
    def grasp_distance_m(self) -> float:
        return self.length_m

    def unstable_spring(self, physics_hz: float) -> tuple[str, str] | None:
        """The first spring too stiff (or damper too strong) for an explicit physics step, as (key, reason).

        Each spring-damper acts on the lightest body it moves: a segment (mass m, principal
        inertias from its box), or two segments for an interior joint (half of that). With
        a = k dt^2 / I and b = c dt / I the semi-implicit Euler step is stable for a < 4 - 2b;
        we ask a + b <= 2, half of that bound, as the margin.
        """
        dt = 1.0 / physics_hz
        m, w, h = self.mass_kg / 4, self.width_m, self.height_m
        seg = self.length_m / 4
        inertia = {"x": m * (w**2 + h**2) / 12, "y": m * (seg**2 + h**2) / 12, "z": m * (seg**2 + w**2) / 12}
        ratio = (h / w) ** 2
        g, comp_k, comp_c = self.grasp, self.compression_stiffness_n_m, self.compression_damping_n_s_m
        bend_k, bend_c = self.bend_stiffness_nm_rad, self.bend_damping_nms_rad
        lightest = min(inertia.values())
        checks = [  # key, stiffness, damping, the inertia (or mass) it moves
            ("grasp.stiffness_n_m", g.stiffness_n_m, g.damping_n_s_m, m),
            ("grasp.rot_stiffness_nm_rad", g.rot_stiffness_nm_rad, g.rot_damping_nms_rad, lightest),
            ("compression_stiffness_n_m", comp_k, comp_c, m / 2),
            ("bend_stiffness_nm_rad", bend_k, bend_c, inertia["z"] / 2),
            ("bend_stiffness_nm_rad", bend_k * ratio, bend_c * ratio, min(inertia["x"], inertia["y"]) / 2),
        ]
        for key, k, c, inert in checks:
            a, b = k * dt**2 / inert, c * dt / inert
            if a + b > 2.0:
                return key, (
                    f"too stiff or too damped for the {physics_hz:g} Hz physics step (k dt^2/I + c dt/I = "
                    f"{a + b:.2f} on {inert:.2g} kg or kg m^2, must be <= 2): lower it, its damping, or "
                    "raise sim.physics_hz or object.mass_kg"
                )
        return None

    @model_validator(mode="after")
    def _compression_shorter_than_a_half(self) -> Bag:
        if self.max_compression_m >= self.length_m / 2:
            raise ValueError(
                f"max_compression_m ({self.max_compression_m}) must be smaller than half of "
                f"length_m ({self.length_m / 2})"
            )
        return self




class Manikin(Strict):
    """A jointed rigid-body manikin lying on its back: torso, head, two arms, two legs."""

    mass_kg: PositiveFloat = 4.0
    length_m: PositiveFloat = 0.9
    friction: NonNegativeFloat = 0.6
    joint_friction_nm: NonNegativeFloat = 0.05


class Sheet(Strict):
    """A cloth held at two corners by the tool and two by the partner, carrying a manikin."""

    kind: Literal["sheet"]
    length_m: PositiveFloat = 1.5
    width_m: PositiveFloat = 0.7
    slack_m: NonNegativeFloat = 0.3
    mass_kg: PositiveFloat = 0.3
    nodes_along: Annotated[int, StrictInput(), Field(ge=3)] = 13
    nodes_across: Annotated[int, StrictInput(), Field(ge=2)] = 6
    grip_m: PositiveFloat = 0.1
    grip_mass_kg: PositiveFloat = 0.2
    spring_stiffness_n_m: PositiveFloat = 400.0
    spring_damping: NonNegativeFloat = 0.05
    bending_stiffness_n_m: NonNegativeFloat = 0.5
    friction: NonNegativeFloat = 0.6
    collision_margin_m: PositiveFloat = 0.01
    manikin: Manikin = Manikin()

    @property
    def grasp_distance_m(self) -> float:
        return self.length_m - self.slack_m

    @model_validator(mode="after")
    def _fits(self) -> Sheet:
        if self.slack_m >= self.length_m:
            raise ValueError(f"slack_m ({self.slack_m}) must be smaller than length_m ({self.length_m})")
        if 2 * self.grip_m > self.width_m:
            raise ValueError(f"grip_m ({self.grip_m}) must be at most half of width_m ({self.width_m})")
        return self


ObjectConfig = Annotated[RigidRod | Rope | Bag | Sheet, Field(discriminator="kind")]


# --- controller ----------------------------------------------------------------------------------


class AdmittanceGains(Strict):
    mass: PositiveVec3
    damping: PositiveVec3


class TranslationGains(Strict):
    window_s: PositiveFloat
    epsilon: PositiveFloat
    rest_displacement_m: NonNegativeFloat


class WBCGains(Strict):
    K: tuple[
        NonNegativeFloat,
        NonNegativeFloat,
        NonNegativeFloat,
        NonNegativeFloat,
        NonNegativeFloat,
        NonNegativeFloat,
    ]
    W1: tuple[PositiveFloat, PositiveFloat, PositiveFloat, PositiveFloat, PositiveFloat, PositiveFloat]
    W2: PositiveFloat
    W3_base: NonNegativeFloat
    W3_arm: NonNegativeFloat
    posture_gain: NonNegativeFloat
    damping_min: PositiveFloat
    damping_max: PositiveFloat
    manipulability_threshold: PositiveFloat
    q_def_arm: tuple[Number, Number, Number, Number, Number, Number]

    @model_validator(mode="after")
    def _damping_range(self) -> WBCGains:
        if self.damping_max < self.damping_min:
            raise ValueError(f"damping_max ({self.damping_max}) must be >= damping_min ({self.damping_min})")
        return self


class RotationConfig(Strict):
    """The Object Rotation unit (Alg. 1 and the cubic plan of Eq. 6); ``enabled: false`` leaves zeta = 0."""

    enabled: Annotated[bool, StrictInput()]
    lower_angle_rad: PositiveFloat
    upper_angle_rad: PositiveFloat
    velocity_rad_s: PositiveFloat
    margin_rad: NonNegativeFloat
    max_speed_mps: PositiveFloat
    max_yaw_rate_rad_s: PositiveFloat

    @model_validator(mode="after")
    def _thresholds_ordered(self) -> RotationConfig:
        if self.upper_angle_rad < self.lower_angle_rad:
            upper, lower = self.upper_angle_rad, self.lower_angle_rad
            raise ValueError(f"upper_angle_rad ({upper}) must be >= lower_angle_rad ({lower})")
        return self


class ControllerConfig(Strict):
    kind: Literal["aci", "admittance", "teleop"]
    admittance: AdmittanceGains
    translation: TranslationGains
    rotation: RotationConfig
    wbc: WBCGains


# --- the partner ---------------------------------------------------------------------------------


class ArmImpedance(Strict):
    stiffness_n_m: PositiveFloat
    damping_n_s_m: NonNegativeFloat
    max_force_n: PositiveFloat
    rot_stiffness_nm_rad: PositiveFloat
    rot_damping_nms_rad: NonNegativeFloat
    max_torque_nm: PositiveFloat


class Segment(Strict):
    """One sub-movement of the partner's torso and hand: a straight displacement at a speed."""

    name: str
    kind: Literal["move"] = "move"
    direction: Vec3
    distance_m: PositiveFloat
    speed_mps: PositiveFloat | None = None
    duration_s: PositiveFloat | None = None
    pause_s: NonNegativeFloat = 0.5
    interval: Integer | None = None

    @field_validator("direction")
    @classmethod
    def _unit(cls, v: Vec3) -> Vec3:
        n = math.sqrt(sum(c * c for c in v))
        if n < 1e-9:
            raise ValueError("direction must not be the zero vector")
        return (v[0] / n, v[1] / n, v[2] / n)

    @model_validator(mode="after")
    def _one_pace(self) -> Segment:
        if (self.speed_mps is None) == (self.duration_s is None):
            raise ValueError("give exactly one of speed_mps or duration_s")
        return self

    @property
    def speed(self) -> float:
        return self.speed_mps if self.speed_mps is not None else self.distance_m / self.duration_s

    @property
    def move_s(self) -> float:
        return self.distance_m / self.speed


class _YawSegment(Strict):
    """A yaw sub-movement: ``angle_rad`` about +z (counter-clockwise seen from above) at a mean rate."""

    name: str
    angle_rad: Number
    yaw_rate_rad_s: PositiveFloat | None = None
    duration_s: PositiveFloat | None = None
    pause_s: NonNegativeFloat = 0.5
    interval: Integer | None = None

    @field_validator("angle_rad")
    @classmethod
    def _nonzero(cls, v: float) -> float:
        if abs(v) < 1e-9:
            raise ValueError("angle_rad must not be zero")
        return v

    @model_validator(mode="after")
    def _one_pace(self) -> _YawSegment:
        if (self.yaw_rate_rad_s is None) == (self.duration_s is None):
            raise ValueError("give exactly one of yaw_rate_rad_s or duration_s")
        return self

    @property
    def move_s(self) -> float:
        return self.duration_s if self.duration_s is not None else abs(self.angle_rad) / self.yaw_rate_rad_s


class TurnSegment(_YawSegment):
    """The torso turns about its vertical axis; the hand is carried around with it, held on the object."""

    kind: Literal["turn"]


class TwistSegment(_YawSegment):
    """The wrist alone yaws (relative to its grip on the object); the torso does not turn."""

    kind: Literal["twist"]


def _segment_kind(value: Any) -> str:
    return value.get("kind", "move") if isinstance(value, dict) else getattr(value, "kind", "move")


AnySegment = Annotated[
    Annotated[Segment, Tag("move")]
    | Annotated[TurnSegment, Tag("turn")]
    | Annotated[TwistSegment, Tag("twist")],
    Discriminator(_segment_kind),
]


class ScriptedMotion(Strict):
    kind: Literal["scripted"]
    start_pause_s: NonNegativeFloat = 0.5
    segments: Annotated[list[AnySegment], Field(min_length=1)]


class RecordedMotion(Strict):
    """A CSV of t, torso_x, torso_y, torso_z, torso_yaw, hand_x, hand_y, hand_z, hand_yaw (world, SI)."""

    kind: Literal["recorded"]
    file: Path


MotionConfig = Annotated[ScriptedMotion | RecordedMotion, Field(discriminator="kind")]


class TorsoSway(Strict):
    """Natural sway: the torso yaws by amplitude_rad sin(2 pi t / period_s) in real time; the hand stays."""

    amplitude_rad: NonNegativeFloat
    period_s: PositiveFloat


class HumanConfig(Strict):
    hand_mass_kg: PositiveFloat
    arm: ArmImpedance
    hand_lag_tolerance_m: PositiveFloat
    object_lag_tolerance_m: PositiveFloat
    patience_s: PositiveFloat
    align_tolerance_m: PositiveFloat | None
    align_pull_gain: NonNegativeFloat
    reaction_time_s: NonNegativeFloat
    motion_noise_m: NonNegativeFloat
    torso_to_hand_m: Vec3
    sway: TorsoSway
    motion: MotionConfig


# --- sensing, safety, simulation -----------------------------------------------------------------


class FTSensorConfig(Strict):
    cutoff_hz: PositiveFloat
    noise_n: NonNegativeFloat


class MoCapConfig(Strict):
    rate_hz: PositiveFloat
    latency_s: NonNegativeFloat
    position_noise_m: NonNegativeFloat
    velocity_filter_hz: PositiveFloat
    yaw_noise_rad: NonNegativeFloat
    yaw_rate_noise_rad_s: NonNegativeFloat


class SensorsConfig(Strict):
    ft: FTSensorConfig
    mocap: MoCapConfig


class SafetyConfig(Strict):
    base_speed_mps: PositiveFloat
    base_yaw_rate_rad_s: PositiveFloat
    max_wrist_force_n: PositiveFloat


class SimConfig(Strict):
    seed: Integer
    duration_s: PositiveFloat
    physics_hz: PositiveFloat
    control_hz: PositiveFloat
    settle_s: NonNegativeFloat

    @model_validator(mode="after")
    def _integer_substeps(self) -> SimConfig:
        ratio = self.physics_hz / self.control_hz
        if ratio < 1 or abs(ratio - round(ratio)) > 1e-9:
            raise ValueError(
                f"physics_hz ({self.physics_hz}) must be an integer multiple of "
                f"control_hz ({self.control_hz})"
            )
        return self

    @property
    def substeps(self) -> int:
        return round(self.physics_hz / self.control_hz)


# --- the user study ------------------------------------------------------------------------------


class StudyConfig(Strict):
    """The ``study:`` section of a study file (a scenario YAML run by ``aci study``).

    ``subjects`` virtual subjects (alternately female and male) drawn from the population
    ``height_cm`` / ``mass_kg`` (mean, standard deviation), each running every controller
    ``repetitions`` times in a random order; ``plane_segment`` names the vertical sub-movement
    whose distance puts the rest of the path at the subject's elbow height.
    """

    seed: Integer
    subjects: Annotated[int, StrictInput(), Field(ge=1)]
    repetitions: Annotated[int, StrictInput(), Field(ge=1)]
    controllers: tuple[Literal["aci", "admittance", "teleop"], Literal["aci", "admittance", "teleop"]]
    height_cm: tuple[PositiveFloat, NonNegativeFloat]
    mass_kg: tuple[PositiveFloat, NonNegativeFloat]
    plane_segment: str | None

    @field_validator("controllers")
    @classmethod
    def _two_controllers(cls, v: tuple[str, str]) -> tuple[str, str]:
        if v[0] == v[1]:
            raise ValueError(f"the two controllers must differ, got {list(v)}")
        return v


class Scenario(Strict):
    name: str
    object: ObjectConfig
    controller: ControllerConfig
    human: HumanConfig
    sensors: SensorsConfig
    safety: SafetyConfig
    sim: SimConfig

    @model_validator(mode="after")
    def _object_springs_stable(self) -> Scenario:
        found = None
        if isinstance(self.object, Bag):
            found = self.object.unstable_spring(self.sim.physics_hz)
        elif isinstance(self.object, Rope):
            found = self.object.unstable_spring(self.sim.physics_hz, self.human.hand_mass_kg)
        if found:
            raise ValueError(f"object.{found[0]}: {found[1]}")
        return self


# --- loading -------------------------------------------------------------------------------------


class _UniqueKeyLoader(yaml.SafeLoader):
    """SafeLoader that rejects a key given twice in one mapping (YAML would silently keep the last)."""

    def construct_mapping(self, node: yaml.MappingNode, deep: bool = False) -> dict[Any, Any]:
        seen: set[Any] = set()
        for key_node, _ in node.value:
            key = self.construct_object(key_node, deep=deep)
            if not isinstance(key, str | int | float | bool):
                continue
            if key in seen:
                mark = key_node.start_mark
                raise yaml.constructor.ConstructorError(None, None, f"duplicate key {key!r}", mark)
            seen.add(key)
        return super().construct_mapping(node, deep=deep)


_UniqueKeyLoader.add_constructor(
    yaml.resolver.BaseResolver.DEFAULT_MAPPING_TAG, _UniqueKeyLoader.construct_mapping
)
# YAML 1.1 reads 5e4 and 2.5e6 as strings (its floats need a dot and a signed exponent); a
# researcher writing a stiffness means the number.
_UniqueKeyLoader.add_implicit_resolver(
    "tag:yaml.org,2002:float",
    re.compile(r"^[-+]?(?:[0-9][0-9_]*)(?:\.[0-9_]*)?[eE][-+]?[0-9]+$"),
    list("-+0123456789"),
)

# Top-level block that ``aci run`` writes into a run's scenario.yaml (seed, versions, command
# line). It describes the run, not the scenario, so loading a run's scenario.yaml ignores it.
META_KEY = "meta"
# Top-level block of a study file: ``load`` checks it and sets it aside (``aci run`` on a study
# file runs one trial with the file's own partner); ``load_study`` returns it.
STUDY_KEY = "study"


def _read_yaml(path: Path) -> dict[str, Any]:
    if not path.is_file():
        raise ScenarioError(path, "", "not a file" if path.exists() else "file not found")
    try:
        text = path.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as exc:
        raise ScenarioError(path, "", f"cannot read the file: {exc}") from None
    try:
        data = yaml.load(text, Loader=_UniqueKeyLoader)  # noqa: S506 - a SafeLoader subclass
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        where = f"line {mark.line + 1}, column {mark.column + 1}: " if mark else ""
        raise ScenarioError(path, "", f"malformed YAML: {where}{getattr(exc, 'problem', exc)}") from None
    if data is None:
        return {}
    if not isinstance(data, dict):
        raise ScenarioError(path, "", f"the top level must be a mapping of keys, got {type(data).__name__}")
    return data


def deep_merge(base: dict[str, Any], override: dict[str, Any]) -> dict[str, Any]:
    """``override`` over ``base``, recursively for mappings; lists and scalars are replaced."""
    out = copy.deepcopy(base)
    for key, value in override.items():
        if isinstance(value, dict) and isinstance(out.get(key), dict):
            out[key] = deep_merge(out[key], value)
        else:
            out[key] = copy.deepcopy(value)
    return out


def apply_override(data: dict[str, Any], assignment: str, source: str = "--set") -> None:
    """Apply ``KEY.PATH=VALUE`` in place; VALUE is parsed as YAML (``[40,40,40]``, ``true``, ``1.2``)."""
    if "=" not in assignment:
        raise ScenarioError(source, assignment, "expected KEY=VALUE, for example object.length_m=1.2")
    key, raw = assignment.split("=", 1)
    key = key.strip()
    if not key or any(not part for part in key.split(".")):
        raise ScenarioError(source, key, "empty key path")
    try:
        value = yaml.load(raw, Loader=_UniqueKeyLoader)  # noqa: S506 - a SafeLoader subclass
    except yaml.YAMLError as exc:
        raise ScenarioError(source, key, f"value {raw!r} is not valid YAML: {exc}") from None
    node: Any = data
    parts = key.split(".")
    for i, part in enumerate(parts):
        last = i == len(parts) - 1
        if isinstance(node, list):
            if not part.isdigit() or int(part) >= len(node):
                raise ScenarioError(source, key, f"{part!r} is not an index of a list of {len(node)}")
            if last:
                node[int(part)] = value
            else:
                node = node[int(part)]
        elif isinstance(node, dict):
            if last:
                node[part] = value
            else:
                node = node.setdefault(part, {})
        else:
            raise ScenarioError(source, key, f"{'.'.join(parts[:i])} is a value, not a mapping")


_TAGS = ("rigid_rod", "rope", "bag", "sheet", "scripted", "recorded", "move", "turn", "twist")


def _error_path(loc: tuple[Any, ...]) -> str:
    # Pydantic puts the discriminator tag into loc (object.rigid_rod.length_m); drop it.
    parts = [str(p) for p in loc if p not in _TAGS]
    return ".".join(parts)


def validate(data: dict[str, Any], source: str | Path) -> Scenario:
    return _validate(Scenario, data, source)


def _validate(model: type[Strict], data: Any, source: str | Path, prefix: str = "") -> Any:
    """``model`` from ``data``; a ScenarioError names the first bad key (under ``prefix``)."""
    try:
        return model.model_validate(data)
    except ValidationError as exc:
        first = exc.errors()[0]
        key = ".".join(filter(None, (prefix, _error_path(first["loc"]))))
        reason = first["msg"]
        if first["type"] == "extra_forbidden":
            reason = "unknown key"
        elif first["type"] == "missing" and first["loc"] and isinstance(first["loc"][-1], int):
            # a tuple given too few values: pydantic reports the first missing position
            key = ".".join(filter(None, (prefix, _error_path(first["loc"][:-1]))))
            reason = f"too few values (item {first['loc'][-1]} is missing)"
        elif first["type"] == "missing":
            reason = "required key is missing"
        elif first["type"] == "union_tag_invalid":
            ctx = first.get("ctx", {})
            tag = ctx.get("discriminator", "kind").strip("'")
            tag = "kind" if tag.endswith("()") else tag  # a callable discriminator (segments) reads `kind`
            key = ".".join(filter(None, (key, tag)))
            reason = f"unknown kind {ctx.get('tag')!r}, expected one of {ctx.get('expected_tags')}"
        elif first["type"] == "model_type":
            reason = f"expected a mapping of keys (got {first['input']!r:.80})"
        elif first["type"] == "value_error":
            reason = reason.removeprefix("Value error, ")
        elif "input" in first:
            got = repr(first["input"])
            reason = f"{reason} (got {got if len(got) <= 80 else got[:77] + '...'})"
        more = len(exc.errors()) - 1
        if more:
            reason += f" (and {more} more error{'s' if more > 1 else ''})"
        raise ScenarioError(source, key, reason) from None


def resolve_dict(path: str | Path, overrides: list[str] | tuple[str, ...] = ()) -> dict[str, Any]:
    """The merged dict (defaults < file < overrides), before validation."""
    path = Path(path)
    own = _read_yaml(path)
    if isinstance(own.get(META_KEY), dict):
        own.pop(META_KEY)
    data = deep_merge(_read_yaml(DEFAULTS_PATH), own)
    for assignment in overrides:
        apply_override(data, assignment)
    human = data.get("human")
    motion = human.get("motion") if isinstance(human, dict) else None
    if isinstance(motion, dict) and motion.get("kind") == "recorded" and isinstance(motion.get("file"), str):
        file = Path(motion["file"])
        motion["file"] = str(file if file.is_absolute() else (path.parent / file).resolve())
    return data


def load(path: str | Path, overrides: list[str] | tuple[str, ...] = ()) -> Scenario:
    """Load and validate a scenario file with ``--set`` style overrides."""
    try:
        data = resolve_dict(path, overrides)
        study = data.pop(STUDY_KEY, None)
        if study is not None:
            _validate(StudyConfig, study, path, STUDY_KEY)
        scenario = validate(data, path)
    except ScenarioError as exc:
        # Say so when the offending value came from the command line rather than the file.
        for assignment in reversed(overrides):
            key = assignment.split("=", 1)[0].strip()
            if exc.key and (exc.key == key or exc.key.startswith(key + ".")):
                raise ScenarioError(exc.file, exc.key, f"{exc.reason} (from --set {assignment})") from None
        raise
    if isinstance(scenario.human.motion, RecordedMotion) and not scenario.human.motion.file.is_file():
        missing = scenario.human.motion.file
        raise ScenarioError(path, "human.motion.file", f"recorded motion file {missing} not found")
    return scenario


def load_study(
    path: str | Path, overrides: list[str] | tuple[str, ...] = ()
) -> tuple[StudyConfig, dict[str, Any]]:
    """A study file's ``study:`` section and its scenario as a merged dict (without ``study``).

    The scenario is checked by :func:`load`; each trial is that dict with its subject's keys.
    A file without its own ``study:`` section is a scenario, not a study: ScenarioError.
    """
    if STUDY_KEY not in _read_yaml(Path(path)):
        raise ScenarioError(path, STUDY_KEY, "required key is missing: a study file is a scenario "
                            "with a study: section (seed, subjects, repetitions, controllers)")
    load(path, overrides)
    data = resolve_dict(path, overrides)
    study = data.pop(STUDY_KEY)
    return _validate(StudyConfig, study, path, STUDY_KEY), data


def dump(scenario: Scenario) -> dict[str, Any]:
    """A plain, YAML-ready dict of the resolved scenario."""
    return scenario.model_dump(mode="json")
