"""Figures of a study from its stats.csv table: the paper's Fig. 9a, Fig. 9b and Fig. 10.

Bars are the means over subjects, whiskers their standard errors; above each pair of bars,
the sign test's stars (``*`` p < 0.05, ``**`` p < 0.01, ``***`` p < 0.001).
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

import numpy as np
import pandas as pd
from matplotlib.axes import Axes
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

FIG9A = "fig9a_alpha.png"
FIG9B = "fig9b_force.png"
FIG10 = "fig10_performance.png"
FIG10_METRICS = ("completion_time_s", "alignment_m", "human_effort_pct")
COLORS = ("tab:blue", "tab:orange")
TITLES = {
    "alpha_mean": r"$\alpha$",
    "mean_force_n": "force amplitude [N]",
    "completion_time_s": "completion time [s]",
    "alignment_m": r"alignment $D_{AM}$ [m]",
    "human_effort_pct": "effort [% of max. arm force]",
    "path_deviation_m": "path deviation [m]",
}


def _values(rows: pd.DataFrame, controller: str) -> tuple[np.ndarray, np.ndarray]:
    mean = pd.to_numeric(rows[f"{controller}_mean"], errors="coerce").to_numpy(float)
    se = pd.to_numeric(rows[f"{controller}_se"], errors="coerce").fillna(0.0).to_numpy(float)
    return mean, se


def _per_interval(stats: pd.DataFrame, metric: str) -> pd.DataFrame:
    rows = stats[(stats["metric"] == metric) & (stats["interval"].astype(str) != "")]
    return rows.assign(_label=rows["interval"].astype(int)).sort_values("_label")


def _paired_bars(ax: Axes, rows: pd.DataFrame, controllers: Sequence[str], labels: Sequence[str],
                 legend: bool = True) -> None:
    """Two bars per row of ``rows`` with their standard errors and the row's stars above them."""
    x = np.arange(len(rows))
    width = 0.38
    tops = np.zeros(len(rows))
    for k, (controller, color) in enumerate(zip(controllers, COLORS, strict=True)):
        mean, se = _values(rows, controller)
        ax.bar(x + (k - 0.5) * width, np.nan_to_num(mean), width, yerr=se, color=color, capsize=3,
               label=controller)
        tops = np.fmax(tops, np.nan_to_num(mean + se))
    lift = 0.04 * (float(np.max(tops)) if len(tops) and np.max(tops) > 0 else 1.0)
    for xi, top, mark in zip(x, tops, rows["stars"].fillna("").astype(str), strict=True):
        if mark:
            ax.text(xi, top + lift, mark, ha="center", va="bottom", fontsize=11)
    ax.set_xticks(x, labels)
    ax.set_ylim(0.0, max(float(np.max(tops)) * 1.3 if len(tops) else 1.0, 1e-9))
    if legend:
        ax.legend(fontsize=8, loc="upper right", ncols=2)


def _save(fig: Figure, path: str | Path) -> Path:
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    FigureCanvasAgg(fig)
    fig.savefig(path, dpi=120)
    return path


def alpha_figure(stats: pd.DataFrame, path: str | Path, controller: str = "aci") -> Path:
    """Fig. 9a: mean alpha per interval under ``controller``, with standard errors."""
    rows = _per_interval(stats, "alpha_mean")
    mean, se = _values(rows, controller)
    fig = Figure(figsize=(4.5, 3.2), layout="constrained")
    ax = fig.add_subplot()
    ax.bar(np.arange(len(rows)), np.nan_to_num(mean), 0.6, yerr=se, color=COLORS[0], capsize=3)
    ax.set_xticks(np.arange(len(rows)), [str(v) for v in rows["_label"]])
    ax.set_ylim(0.0, 1.05)
    ax.set_xlabel("interval")
    ax.set_ylabel(TITLES["alpha_mean"])
    ax.set_title(f"(a) adaptive index per interval ({controller})", fontsize=10)
    return _save(fig, path)


def interval_figure(stats: pd.DataFrame, path: str | Path, controllers: Sequence[str],
                    metric: str = "mean_force_n") -> Path:
    """Fig. 9b: ``metric`` per interval for both controllers, with the sign test's stars."""
    rows = _per_interval(stats, metric)
    fig = Figure(figsize=(5.0, 3.2), layout="constrained")
    ax = fig.add_subplot()
    _paired_bars(ax, rows, controllers, [str(v) for v in rows["_label"]])
    ax.set_xlabel("interval")
    ax.set_ylabel(TITLES.get(metric, metric))
    ax.set_title(f"(b) {TITLES.get(metric, metric)} per interval", fontsize=10)
    return _save(fig, path)


def performance_figure(stats: pd.DataFrame, path: str | Path, controllers: Sequence[str],
                       metrics: Sequence[str] = FIG10_METRICS) -> Path:
    """Fig. 10: the task metrics (one panel each) for both controllers, with the sign test's stars."""
    whole = stats[stats["interval"].astype(str) == ""]
    fig = Figure(figsize=(3.0 * len(metrics), 3.2), layout="constrained")
    for i, metric in enumerate(metrics):
        ax = fig.add_subplot(1, len(metrics), i + 1)
        _paired_bars(ax, whole[whole["metric"] == metric], controllers, [""], legend=i == 0)
        ax.set_title(f"({chr(ord('a') + i)}) {TITLES.get(metric, metric)}", fontsize=10)
    return _save(fig, path)
