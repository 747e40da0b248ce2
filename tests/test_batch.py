"""``run_batch`` and ``aci batch`` on short real simulations, the progress bar, and bench_sim."""

from __future__ import annotations

import io
import json
import subprocess
import sys
from pathlib import Path

import pandas as pd
import pytest

from aci_cli import batch, results
from aci_cli.config import ScenarioError

ROOT = Path(__file__).resolve().parents[1]
ROD = ROOT / "scenarios" / "extremities_rigid_rod.yaml"
ROPE = ROOT / "scenarios" / "extremities_rope.yaml"
SHORT = ["sim.duration_s=1.5"]  # long enough for the partner to start moving


# --- no simulation ---------------------------------------------------------------------------------


def test_parse_controllers():
    assert batch.parse_controllers(None) == ["aci", "admittance", "teleop"]
    assert batch.parse_controllers("teleop, aci,teleop") == ["teleop", "aci"]
    assert batch.parse_controllers(["aci,admittance"]) == ["aci", "admittance"]
    with pytest.raises(ScenarioError) as info:
        batch.parse_controllers("aci,pid")
    assert info.value.key == "controller.kind" and "'pid'" in info.value.reason


def test_prepare_checks_every_file_first(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text(ROD.read_text().replace("mass_kg: 1.5", "mass_kg: heavy"))
    with pytest.raises(ScenarioError) as info:
        batch.run_batch([ROD, bad], ["aci"], [], 1, tmp_path / "out", progress=False)
    assert info.value.key == "object.mass_kg" and info.value.file == str(bad)
    assert not (tmp_path / "out").exists()


def test_prepare_makes_one_job_per_scenario_and_controller(tmp_path):
    jobs = batch.prepare([ROD, ROPE, ROD], ["teleop", "aci"], ["sim.seed=4"], tmp_path)
    assert [(j.scenario.name, j.scenario.controller.kind) for j in jobs] == [
        ("extremities_rigid_rod", "teleop"), ("extremities_rigid_rod", "aci"),
        ("extremities_rope", "teleop"), ("extremities_rope", "aci"),
    ]
    assert all(j.scenario.sim.seed == 4 for j in jobs)
    assert jobs[3].run_dir == tmp_path / "extremities_rope" / "aci"


def test_progress_bar_in_a_log_prints_tenths():
    stream = io.StringIO()
    bar = batch.ProgressBar("batch", stream=stream)
    for i in range(101):
        bar.update(i / 100, f"{i}/100")
    bar.close()
    lines = stream.getvalue().splitlines()
    assert len(lines) == 11 and lines[-1].startswith("batch  [") and "100%" in lines[-1]
    assert "ETA" in lines[5] and "elapsed" in lines[5]


def test_tool_travel_is_the_largest_distance_from_the_start():
    ts = pd.DataFrame({"tool_x": [1.0, 1.3, 1.0], "tool_y": [0.0, 0.4, 0.0], "tool_z": [0.5, 0.5, 0.5]})
    assert batch.tool_travel_m(ts) == pytest.approx(0.5)


# --- real simulations ------------------------------------------------------------------------------


def test_run_batch_in_processes(tmp_path):
    """Two controllers on two spawned workers: folders, summary, the comparison figure."""
    out = tmp_path / "batch"
    summary = batch.run_batch([ROD], ["aci", "teleop"], SHORT, 2, out, progress=False)
    assert list(summary[["scenario", "controller"]].itertuples(index=False, name=None)) == [
        ("extremities_rigid_rod", "aci"), ("extremities_rigid_rod", "teleop"),
    ]
    assert summary["failure"].isna().all(), summary["failure"].tolist()
    on_disk = pd.read_csv(out / "summary.csv")
    assert list(on_disk.columns[:2]) == ["scenario", "controller"]
    for key in ("completed", "completion_time_s", "alignment_m", "mean_force_n", "peak_force_n", "alpha_mean",
                "ee_hand_velocity_rms_mps", "human_effort_pct", "protective_stops", "real_time_factor",
                "tool_travel_m"):
        assert key in on_disk.columns, key
    assert "intervals" not in on_disk.columns  # only scalars in the summary
    for controller in ("aci", "teleop"):
        run = out / "extremities_rigid_rod" / controller
        assert results.is_complete(run), run
        assert (run / "plots" / "run.png").is_file()
        assert json.loads((run / "metrics.json").read_text())["completed"] is False  # 1.5 s is short
    assert (out / "extremities_rigid_rod" / "comparison.png").is_file()


def test_aci_batch_command_serial(tmp_path):
    """`aci batch` in one process (--jobs 1): exit 0, the table, summary.csv, progress on stderr."""
    out = tmp_path / "b"
    proc = subprocess.run(
        [sys.executable, "-m", "aci_cli.cli", "batch", str(ROPE), "--controllers", "admittance",
         "--set", SHORT[0], "--jobs", "1", "--out", str(out)],
        capture_output=True, text=True, cwd=ROOT, timeout=300,
    )
    assert proc.returncode == 0, proc.stderr[-2000:]
    assert "Traceback" not in proc.stderr
    assert "runs" in proc.stderr and "100%" in proc.stderr
    assert proc.stdout.splitlines()[0].split()[:2] == ["scenario", "controller"]
    assert "extremities_rope" in proc.stdout and f"summary: {out / 'summary.csv'}" in proc.stdout
    assert len(pd.read_csv(out / "summary.csv")) == 1
    assert results.is_complete(out / "extremities_rope" / "admittance")


def test_bench_sim_json(tmp_path):
    proc = subprocess.run(
        [sys.executable, "-m", "aci_cli.cli", "bench", "sim", str(ROD), "--controllers", "aci",
         "--duration", "1", "--json"],
        capture_output=True, text=True, cwd=ROOT, timeout=300,
    )
    assert proc.returncode == 0, proc.stderr[-2000:]
    (row,) = json.loads(proc.stdout)  # stdout is pure JSON (PyBullet's chatter goes to stderr)
    assert (row["scenario"], row["controller"]) == ("extremities_rigid_rod", "aci")
    assert row["sim_s"] > 0 and row["wall_s"] > 0 and row["physics_wall_s"] > 0
    assert row["real_time_factor"] == pytest.approx(row["sim_s"] / row["wall_s"])
    assert row["loop_over_physics"] == pytest.approx(row["wall_s"] / row["physics_wall_s"])
    assert row["controller_median_ms"] > 0
    assert row["setup_s"] > 0  # building the world and settling the grasp, outside the loop's wall
    shares = [row["physics_share"], row["controller_share"], row["rest_share"]]
    assert all(0.0 < x < 1.0 for x in shares) and sum(shares) == pytest.approx(1.0)
