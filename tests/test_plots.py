"""Tests for aci_cli.analysis.plots: the PNGs are written, non-trivial, and no figure is left open."""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd
import pytest

from aci_cli.analysis.plots import comparison_figure, rotation_figure, run_figure
from aci_cli.sim.result import TIMESERIES_COLUMNS

PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"


def synthetic_run(kind: str, seconds: float = 6.0, dt: float = 0.01) -> pd.DataFrame:
    """A plausible carry along x then z: the hand moves, the robot follows per controller kind."""
    t = np.arange(0.0, seconds, dt)
    ts = pd.DataFrame(0.0, index=range(len(t)), columns=list(TIMESERIES_COLUMNS))
    ts["t"] = t
    bump = lambda t0: np.where((t > t0) & (t < t0 + 2.0), np.sin(np.pi * (t - t0) / 2.0) ** 2, 0.0)  # noqa: E731
    ts["v_h_x"], ts["v_h_z"] = 0.3 * bump(0.5), -0.15 * bump(3.2)
    ts["moving"] = ((ts["v_h_x"].abs() + ts["v_h_z"].abs()) > 1e-6).astype(int)
    share = {"aci": 0.3, "admittance": 1.0, "teleop": 0.0}[kind]
    for a in "xyz":
        ts[f"v_adm_{a}"] = share * np.roll(ts[f"v_h_{a}"], 5)
        ts[f"v_ee_{a}"] = np.roll(ts[f"v_h_{a}"], 8) * (1.0 if kind != "admittance" else 0.6)
        ts[f"f_{a}"] = 30.0 * ts[f"v_adm_{a}"]
    if kind == "aci":
        ts["alpha"] = np.where(ts["moving"] == 1, 0.7, 0.0)
    elif kind == "teleop":
        ts["alpha"] = 1.0
    ts["human_force_n"] = 40.0 * (ts["v_h_x"].abs() + ts["v_h_z"].abs()) * (1.0 - share / 2)
    return ts


def assert_png(path, min_bytes: int = 15_000) -> None:
    data = path.read_bytes()
    assert data[:8] == PNG_SIGNATURE
    width, height = int.from_bytes(data[16:20], "big"), int.from_bytes(data[20:24], "big")
    assert width > 500 and height > 400
    assert len(data) > min_bytes


@pytest.fixture(autouse=True)
def no_figures_left_open():
    before = plt.get_fignums()
    yield
    assert plt.get_fignums() == before


def test_run_figure_writes_a_png(tmp_path):
    out = run_figure(synthetic_run("aci"), tmp_path / "plots" / "run.png", "rope, ACI")
    assert out == tmp_path / "plots" / "run.png"
    assert_png(out)


def test_run_figure_without_alpha_is_smaller(tmp_path):
    ts = synthetic_run("admittance")
    with_alpha = run_figure(ts, tmp_path / "a.png", "with", alpha=True)
    without = run_figure(ts.drop(columns=["alpha"]), tmp_path / "b.png", "without")
    h = lambda p: int.from_bytes(p.read_bytes()[20:24], "big")  # noqa: E731
    assert h(without) < h(with_alpha)


def test_run_figure_needs_time(tmp_path):
    with pytest.raises(ValueError, match="'t'"):
        run_figure(pd.DataFrame({"alpha": [0.0]}), tmp_path / "x.png", "no time")


def test_comparison_figure_writes_a_png(tmp_path):
    runs = {kind: synthetic_run(kind) for kind in ("admittance", "teleop", "aci")}
    out = comparison_figure(runs, tmp_path / "comparison.png", "rope: three controllers")
    assert_png(out, min_bytes=30_000)
    width = int.from_bytes(out.read_bytes()[16:20], "big")
    assert width > 1200  # three columns


def test_comparison_figure_rejects_nothing_to_compare(tmp_path):
    with pytest.raises(ValueError, match="empty"):
        comparison_figure({}, tmp_path / "x.png", "none")


def synthetic_turn(seconds: float = 12.0, dt: float = 0.01) -> pd.DataFrame:
    """A torso turn of 1.5 rad, detected when it stops, then the planned rotation (Fig. 11's shape)."""
    ts = synthetic_run("aci", seconds, dt)
    t = ts["t"].to_numpy()
    turn = 1.5 * np.clip((t - 2.0) / 3.0, 0.0, 1.0)
    come_round = 1.5 * np.clip((t - 5.2) / 4.0, 0.0, 1.0)
    ts["theta_t_w"] = np.pi + turn
    ts["theta_h_w"] = np.pi + come_round
    ts["theta_h_t"] = ts["theta_h_w"] - ts["theta_t_w"]
    ts["theta_t_w_dot"] = np.gradient(ts["theta_t_w"], t)
    ts["zeta"] = ((t >= 5.2) & (t < 9.2)).astype(float)
    return ts


def test_rotation_figure_writes_the_seven_panels_of_fig_11(tmp_path):
    path = rotation_figure(synthetic_turn(), tmp_path / "rotation.png", "turn", 0.4, 0.05)
    assert_png(path, min_bytes=40_000)
    width, height = (int.from_bytes(path.read_bytes()[i : i + 4], "big") for i in (16, 20))
    assert height > width  # seven stacked panels


def test_rotation_figure_names_the_missing_columns(tmp_path):
    ts = synthetic_turn().drop(columns=["theta_h_t", "theta_t_w_dot"])
    with pytest.raises(ValueError, match="theta_h_t, theta_t_w_dot"):
        rotation_figure(ts, tmp_path / "rotation.png", "turn", 0.4, 0.05)
