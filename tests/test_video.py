"""``aci run --video``: a short rigid-rod run written as an mp4 with one frame per 1 / fps of simulated
time, frames that change as the partner moves; without imageio, exit 2 naming the ``video`` extra."""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
from typer.testing import CliRunner

from aci_cli.cli import app

ROD = Path(__file__).resolve().parents[1] / "scenarios" / "extremities_rigid_rod.yaml"


def _run(tmp_path: Path, *extra: str):
    args = [
        "run",
        str(ROD),
        "--out",
        str(tmp_path / "run"),
        "-q",
        "--set",
        "sim.duration_s=2.0",
        "--set",
        "human.motion.start_pause_s=0.2",
        *extra,
    ]
    return CliRunner().invoke(app, args)


def test_video_has_duration_times_fps_frames_that_change(tmp_path):
    import imageio.v2 as imageio

    video = tmp_path / "rod.mp4"
    res = _run(tmp_path, "--video", str(video), "--video-fps", "10")
    assert res.exit_code == 0, res.output
    assert "video:" in res.output
    with imageio.get_reader(str(video)) as reader:
        assert reader.get_meta_data()["fps"] == 10
        frames = [np.asarray(f, dtype=float) for f in reader]
    assert len(frames) == 20  # 2.0 s x 10 fps
    assert frames[0].shape == (480, 640, 3)
    assert max(np.abs(f - frames[0]).mean() for f in frames[1:]) > 0.5  # the partner and robot move


def test_missing_imageio_is_bad_input_naming_the_extra(tmp_path, monkeypatch):
    monkeypatch.setitem(sys.modules, "imageio", None)  # `import imageio` raises ImportError
    monkeypatch.setitem(sys.modules, "imageio.v2", None)
    res = _run(tmp_path, "--video", str(tmp_path / "x.mp4"))
    assert res.exit_code == 2
    assert "video" in res.output and "aci[video]" in res.output
    assert "Traceback" not in res.output
    assert not (tmp_path / "run").exists()  # nothing ran
