"""Scenario loading: defaults, the extremities scenarios, --set overrides and every kind of bad input."""

from __future__ import annotations

from pathlib import Path

import pytest
import yaml

from aci_cli import config
from aci_cli.config import ScenarioError

ROOT = Path(__file__).resolve().parents[1]
ROD = ROOT / "scenarios" / "extremities_rigid_rod.yaml"
ROPE = ROOT / "scenarios" / "extremities_rope.yaml"

MINIMAL = """\
name: minimal
object: {kind: rigid_rod}
human:
  motion:
    kind: scripted
    segments:
      - {name: x_forward, direction: [1, 0, 0], distance_m: 0.5, speed_mps: 0.15}
"""


def write(tmp_path: Path, text: str, name: str = "s.yaml") -> Path:
    path = tmp_path / name
    path.write_text(text)
    return path


def error(path, overrides=()) -> ScenarioError:
    with pytest.raises(ScenarioError) as info:
        config.load(path, overrides)
    return info.value


# --- good input ----------------------------------------------------------------------------------


def test_defaults_are_merged_under_a_minimal_scenario(tmp_path):
    s = config.load(write(tmp_path, MINIMAL))
    defaults = yaml.safe_load(config.DEFAULTS_PATH.read_text())
    assert s.controller.kind == defaults["controller"]["kind"]
    assert s.controller.admittance.mass == (6.0, 6.0, 6.0)  # paper: M_adm = diag(6, 6, 6)
    assert s.controller.admittance.damping == (30.0, 30.0, 30.0)  # D_adm = diag(30, 30, 30)
    assert s.controller.translation.window_s == 0.25  # W_l
    assert s.sim.physics_hz == 1000.0 and s.sim.control_hz == 500.0 and s.sim.substeps == 2
    assert s.sensors.mocap.rate_hz == 60.0
    assert s.object.length_m == 1.0  # the model's own default


def test_rigid_rod_scenario():
    s = config.load(ROD)
    assert s.name == "extremities_rigid_rod"
    assert (s.object.kind, s.object.length_m, s.object.mass_kg) == ("rigid_rod", 1.0, 1.5)
    assert 40 <= s.sim.duration_s <= 50


def test_rope_scenario():
    s = config.load(ROPE)
    assert s.name == "extremities_rope"
    o = s.object
    assert (o.kind, o.length_m, o.slack_m, o.links, o.mass_kg) == ("rope", 1.3, 0.35, 24, 0.05)
    assert o.grasp_distance_m == pytest.approx(0.95)


@pytest.mark.parametrize("path", [ROD, ROPE], ids=["rod", "rope"])
def test_extremities_script_moves_along_x_y_z_and_back(path):
    s = config.load(path)
    segments = s.human.motion.segments
    assert [g.name for g in segments] == ["x_forward", "x_back", "y_left", "y_right", "z_up", "z_down"]
    net = [sum(g.direction[i] * g.distance_m for g in segments) for i in range(3)]
    assert net == pytest.approx([0, 0, 0], abs=1e-9)  # the partner ends where they started
    for g in segments:
        assert g.pause_s == 1.0
        assert sum(abs(c) > 0 for c in g.direction) == 1  # one axis at a time
    nominal = s.human.motion.start_pause_s + sum(g.distance_m / g.speed + g.pause_s for g in segments)
    assert nominal < s.sim.duration_s  # time left for a partner who has to wait for the robot


def test_both_extremities_run_the_same_script():
    assert config.load(ROD).human.motion == config.load(ROPE).human.motion


def test_set_scalar():
    s = config.load(ROD, ["object.length_m=1.2", "sim.seed=3", "controller.kind=teleop"])
    assert (s.object.length_m, s.sim.seed, s.controller.kind) == (1.2, 3, "teleop")


def test_exponent_floats_are_numbers_in_files_and_set(tmp_path):
    """YAML 1.1 reads 5e4 as a string; a scenario means the number."""
    sc = config.load(ROPE, ["object.axial_rigidity_n=2.5e4"])
    assert sc.object.axial_rigidity_n == 25000.0
    text = ROPE.read_text().replace("kind: rope", "kind: rope\n  axial_rigidity_n: 4e4", 1)
    assert config.load(write(tmp_path, text)).object.axial_rigidity_n == 40000.0
    assert config.load(ROPE, ["sim.seed=3"]).sim.seed == 3  # integers stay integers


def test_set_list_value():
    s = config.load(ROD, ["controller.admittance.damping=[40,40,40]"])
    assert s.controller.admittance.damping == (40.0, 40.0, 40.0)


def test_set_list_index():
    s = config.load(ROD, ["human.motion.segments.0.distance_m=0.3"])
    assert s.human.motion.segments[0].distance_m == 0.3
    assert s.human.motion.segments[1].distance_m == 0.5  # the others untouched


def test_later_set_wins():
    assert config.load(ROD, ["sim.seed=1", "sim.seed=2"]).sim.seed == 2


def test_dump_round_trips(tmp_path):
    s = config.load(ROPE, ["sim.seed=7"])
    path = write(tmp_path, yaml.safe_dump({**config.dump(s), "meta": {"seed": 7, "command": "aci run"}}))
    assert config.load(path) == s  # a run's scenario.yaml, meta block and all, re-runs as it ran


# --- bad input -----------------------------------------------------------------------------------


def test_unknown_key_names_the_key_path(tmp_path):
    e = error(write(tmp_path, MINIMAL + "sim: {seed: 1, colour: red}\n"))
    assert (e.key, e.reason) == ("sim.colour", "unknown key")
    assert Path(e.file).name == "s.yaml"


def test_unknown_key_from_set_names_the_key_path():
    e = error(ROD, ["object.colour=red"])
    assert e.key == "object.colour" and "unknown key" in e.reason and "--set" in e.reason


def test_unknown_key_inside_a_list_item():
    e = error(ROD, ["human.motion.segments.2.sped=1"])
    assert e.key == "human.motion.segments.2.sped"


@pytest.mark.parametrize(
    ("assignment", "key"),
    [
        ("object.length_m=long", "object.length_m"),
        ("object.length_m=true", "object.length_m"),  # a bool is not a number
        ("sim.seed=1.5", "sim.seed"),
        ("controller.admittance.damping=[40,40]", "controller.admittance.damping"),
        ("controller.admittance.damping=40", "controller.admittance.damping"),
        ("controller.kind=pid", "controller.kind"),
        ("object.kind=jelly", "object.kind"),
        ("object.length_m=-1", "object.length_m"),
        ("human=3", "human"),
    ],
)
def test_wrong_type_or_value_names_the_key(assignment, key):
    e = error(ROD, [assignment])
    assert e.key == key, e
    assert e.reason


def test_wrong_type_in_the_file(tmp_path):
    e = error(write(tmp_path, MINIMAL.replace("distance_m: 0.5", "distance_m: far")))
    assert e.key == "human.motion.segments.0.distance_m"
    assert "number" in e.reason and "far" in e.reason


def test_malformed_yaml_names_the_line(tmp_path):
    e = error(write(tmp_path, "name: x\nobject:\n  kind: rope\n   length_m: 1\n"))
    assert "malformed YAML" in e.reason and "line 4" in e.reason


def test_unclosed_bracket_names_a_line(tmp_path):
    e = error(write(tmp_path, "name: x\nobject: [1, 2\n"))
    assert "malformed YAML" in e.reason and "line" in e.reason


def test_duplicate_key_is_rejected_with_its_line(tmp_path):
    e = error(write(tmp_path, MINIMAL + "sim:\n  seed: 1\n  seed: 2\n"))
    assert "duplicate key 'seed'" in e.reason and "line 10" in e.reason


def test_top_level_must_be_a_mapping(tmp_path):
    assert "mapping" in error(write(tmp_path, "- 1\n- 2\n")).reason


def test_missing_file(tmp_path):
    e = error(tmp_path / "nope.yaml")
    assert e.reason == "file not found" and e.file.endswith("nope.yaml")


def test_missing_required_key(tmp_path):
    e = error(write(tmp_path, MINIMAL.replace("name: minimal\n", "")))
    assert (e.key, e.reason) == ("name", "required key is missing")


def test_rope_slack_not_shorter_than_length_is_rejected():
    for slack in ("1.3", "2.0"):
        e = error(ROPE, [f"object.slack_m={slack}"])
        assert e.key == "object" and "slack_m" in e.reason and "length_m" in e.reason


def test_a_rope_too_stiff_for_the_physics_step_is_rejected():
    # (EA / L) dt^2 / m = 2.5e6 / 1.3 * 1e-6 / 1 kg = 1.92, plus c dt / m = 0.1: over 2
    e = error(ROPE, ["object.axial_rigidity_n=2.5e6"])
    assert "object.axial_rigidity_n: too stiff" in str(e) and "sim.physics_hz" in str(e)
    config.load(ROPE, ["object.axial_rigidity_n=2.5e6", "human.hand_mass_kg=2.0"])  # a heavier hand: 1.01


def test_segment_with_both_speed_and_duration_is_rejected():
    e = error(ROD, ["human.motion.segments.1.duration_s=3"])
    assert e.key == "human.motion.segments.1"
    assert "speed_mps" in e.reason and "duration_s" in e.reason


def test_segment_with_neither_speed_nor_duration_is_rejected(tmp_path):
    e = error(write(tmp_path, MINIMAL.replace(", speed_mps: 0.15", "")))
    assert e.key == "human.motion.segments.0" and "exactly one" in e.reason


def test_recorded_motion_file_missing(tmp_path):
    text = MINIMAL.split("human:")[0] + "human:\n  motion: {kind: recorded, file: walk.csv}\n"
    e = error(write(tmp_path, text))
    assert e.key == "human.motion.file" and "walk.csv" in e.reason and "not found" in e.reason


def test_recorded_motion_file_is_relative_to_the_scenario(tmp_path):
    (tmp_path / "walk.csv").write_text("t,torso_x,torso_y,torso_z,torso_yaw,hand_x,hand_y,hand_z,hand_yaw\n")
    text = MINIMAL.split("human:")[0] + "human:\n  motion: {kind: recorded, file: walk.csv}\n"
    s = config.load(write(tmp_path, text))
    assert s.human.motion.file == (tmp_path / "walk.csv").resolve()


@pytest.mark.parametrize(
    ("assignment", "fragment"),
    [
        ("object.length_m", "KEY=VALUE"),
        ("=3", "empty key"),
        ("object..length_m=3", "empty key"),
        ("human.motion.segments.9.distance_m=0.3", "not an index"),
        ("name.first=x", "not a mapping"),
    ],
)
def test_bad_set_syntax(assignment, fragment):
    e = error(ROD, [assignment])
    assert e.file == "--set" and fragment in e.reason


def test_error_message_has_file_key_and_reason():
    e = error(ROD, ["object.colour=red"])
    assert str(e).startswith(f"{ROD}: object.colour: unknown key")


def test_segment_kinds_default_to_move_and_name_the_bad_kind():
    turn = "{name: turn, kind: turn, angle_rad: 1.0, yaw_rate_rad_s: 0.5}"
    s = config.load(ROD, [f"human.motion.segments.1={turn}"])
    assert s.human.motion.segments[0].kind == "move" and s.human.motion.segments[1].kind == "turn"
    e = error(ROD, ["human.motion.segments.1.kind=spin"])
    assert e.key == "human.motion.segments.1.kind" and "'move', 'turn', 'twist'" in e.reason
    e = error(ROD, ["human.motion.segments.1={name: t, kind: twist, angle_rad: 0.5}"])
    assert e.key == "human.motion.segments.1" and "exactly one of yaw_rate_rad_s or duration_s" in e.reason


def test_rotation_thresholds_must_be_ordered():
    assert config.load(ROD).controller.rotation.lower_angle_rad == 0.4  # the paper's, from the defaults
    e = error(ROD, ["controller.rotation.upper_angle_rad=0.3"])
    assert e.key == "controller.rotation" and "must be >= lower_angle_rad" in e.reason
    e = error(ROD, ["controller.rotation.enabled=1"])
    assert e.key == "controller.rotation.enabled"


# --- study files ---------------------------------------------------------------------------------

STUDY = MINIMAL + """\
study:
  seed: 3
  subjects: 4
  repetitions: 2
"""


def test_study_section_over_the_defaults(tmp_path):
    study, base = config.load_study(write(tmp_path, STUDY))
    assert (study.seed, study.subjects, study.repetitions) == (3, 4, 2)
    assert study.controllers == ("aci", "admittance") and study.height_cm == (172.4, 10.1)
    assert config.STUDY_KEY not in base and base["name"] == "minimal"
    study, _ = config.load_study(write(tmp_path, STUDY), ["study.subjects=12"])
    assert study.subjects == 12


def test_run_on_a_study_file_ignores_the_study_section(tmp_path):
    assert config.load(write(tmp_path, STUDY)) == config.load(write(tmp_path, MINIMAL, "plain.yaml"))


def test_a_plain_scenario_is_not_a_study(tmp_path):
    path = write(tmp_path, MINIMAL)
    with pytest.raises(ScenarioError) as info:
        config.load_study(path)
    assert info.value.key == "study" and "study: section" in info.value.reason


@pytest.mark.parametrize(
    ("assignment", "key", "fragment"),
    [
        ("study.subject=3", "study.subject", "unknown key"),
        ("study.subjects=0", "study.subjects", "greater than or equal to 1"),
        ("study.repetitions=two", "study.repetitions", "valid integer"),
        ("study.controllers=[aci,aci]", "study.controllers", "must differ"),
        ("study.controllers=[aci,pid]", "study.controllers.1", "'aci', 'admittance' or 'teleop'"),
        ("study.height_cm=[172]", "study.height_cm", "too few values"),
    ],
)
def test_bad_study_keys_name_the_key_in_run_and_study(tmp_path, assignment, key, fragment):
    path = write(tmp_path, STUDY)
    for loader in (config.load, config.load_study):
        with pytest.raises(ScenarioError) as info:
            loader(path, [assignment])
        assert info.value.key == key and fragment in info.value.reason, info.value
        assert info.value.file == str(path) and "--set" in info.value.reason
