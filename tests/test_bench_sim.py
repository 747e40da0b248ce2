"""``aci bench sim``: the closed loop against physics alone (aci_cli.experiments.bench_sim)."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
ROD = ROOT / "scenarios" / "extremities_rigid_rod.yaml"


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
    # ... and by the loop's parts, which together are the loop (the laps leave nothing out)
    from aci_cli.sim.runner import PARTS

    parts = [row[f"{part}_us"] for part in PARTS]
    assert all(x > 0.0 for x in parts)
    assert sum(parts) == pytest.approx(row["loop_us"], rel=0.02)
    steps = row["sim_s"] * 500  # the default 500 Hz control
    assert row["physics_only_us"] == pytest.approx(row["physics_wall_s"] / steps * 1e6, rel=1e-6)


def test_the_baseline_runs_between_the_loop_s_chunks():
    """The loop's frame hook steps the physics-only world a chunk after each chunk of the loop's."""
    from aci_cli.experiments.bench_sim import BASELINE_CHUNK, _interleaving

    class Baseline:
        def __init__(self):
            self.calls = []

        def step(self, n):
            self.calls.append((k, n))

    baseline = Baseline()
    hook = _interleaving(baseline, 500.0)
    for k in range(2 * BASELINE_CHUNK + 10):
        hook(k / 500.0, None)
    assert baseline.calls == [(BASELINE_CHUNK, BASELINE_CHUNK), (2 * BASELINE_CHUNK, BASELINE_CHUNK)]
