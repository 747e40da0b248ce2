"""Figures of runs: the paper's Figs. 4-7 (alpha, velocities, forces) and Fig. 11 (the rotation panels)."""

from __future__ import annotations

import re
from collections.abc import Collection, Mapping
from pathlib import Path

import numpy as np
import pandas as pd
from matplotlib.axes import Axes
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

# Figures are drawn on a bare Figure with the Agg canvas: no pyplot, no display, no global
# figure registry, so nothing is left open and nothing needs closing.

AXIS_COLORS = {"x": "tab:red", "y": "tab:green", "z": "tab:blue"}
VECTORS = {  # panel key -> (column prefix, y label)
    "v_ee": ("v_ee_", r"$v_{ee}$ [m/s]"),
    "v_adm": ("v_adm_", r"$v_{adm}$ [m/s]"),
    "v_h": ("v_h_", r"$v_h$ [m/s]"),
    "force": ("f_", r"$F_H$ [N]"),
}
_ACI_NAME = re.compile(r"(^|[^a-z])aci([^a-z]|$)")


def _has(ts: pd.DataFrame, column: str) -> bool:
    return column in ts.columns and bool(np.isfinite(pd.to_numeric(ts[column], errors="coerce")).any())


def _has_vector(ts: pd.DataFrame, prefix: str) -> bool:
    return all(f"{prefix}{a}" in ts.columns for a in "xyz")


def _shade(ax: Axes, ts: pd.DataFrame, column: str, color: str, alpha: float) -> None:
    """Shade the time spans where ``column`` is 1 (the partner moving, a protective stop)."""
    if column not in ts.columns or not len(ts):
        return
    t = ts["t"].to_numpy(dtype=float)
    on = ts[column].to_numpy(dtype=float) == 1
    edges = np.flatnonzero(np.diff(np.concatenate([[0], on.astype(int), [0]])))
    for start, stop in zip(edges[::2], edges[1::2], strict=True):
        ax.axvspan(t[start], t[min(stop, len(t) - 1)], color=color, alpha=alpha, lw=0, zorder=0)


def _shade_all(ax: Axes, ts: pd.DataFrame) -> None:
    _shade(ax, ts, "moving", "0.5", 0.12)
    _shade(ax, ts, "protective_stop", "tab:red", 0.25)


def _plot_alpha(ax: Axes, ts: pd.DataFrame) -> None:
    ax.plot(ts["t"], ts["alpha"], color="k", lw=1.2, label=r"$\alpha$")
    if _has(ts, "zeta") and (ts["zeta"].fillna(0) != 0).any():
        ax.plot(ts["t"], ts["zeta"], color="tab:purple", lw=1.0, ls="--", label=r"$\zeta$")
        ax.legend(loc="upper right", fontsize=8)
    ax.set_ylim(-0.05, 1.05)
    ax.set_ylabel(r"$\alpha$")


def _plot_vector(ax: Axes, ts: pd.DataFrame, prefix: str, ylabel: str, legend: bool) -> None:
    for a in "xyz":
        ax.plot(ts["t"], ts[f"{prefix}{a}"], color=AXIS_COLORS[a], lw=1.0, label=a)
    ax.axhline(0.0, color="0.6", lw=0.6, zorder=1)
    ax.set_ylabel(ylabel)
    if legend:
        ax.legend(loc="upper right", ncol=3, fontsize=8, frameon=False)


def _save(fig: Figure, path: str | Path) -> Path:
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    FigureCanvasAgg(fig)
    fig.savefig(path, dpi=110)
    fig.clear()
    return path


def run_figure(timeseries: pd.DataFrame, path: str | Path, title: str, alpha: bool | None = None) -> Path:
    r"""One run as stacked panels over time, as in the paper's Figs. 5 and 7.

    Panels, top to bottom: :math:`\alpha` (and :math:`\zeta` when it is ever non-zero),
    :math:`v_{ee}`, :math:`v_{adm}`, :math:`v_h` (x red, y green, z blue), the F/T force
    :math:`F_H` and the partner's arm force. Grey bands mark the partner's sub-movements
    (``moving``), red bands protective stops. Panels whose columns are missing are left out.

    Args:
        timeseries: A run's time series (``aci_cli.sim.result.TIMESERIES_COLUMNS``).
        path: PNG file to write (parent folders are created).
        title: Figure title.
        alpha: Draw the alpha panel; ``None`` (default) draws it when the column has values.

    Returns:
        ``path``.
    """
    if "t" not in timeseries.columns:
        raise ValueError("timeseries needs a 't' column (seconds) to plot against")
    ts = timeseries
    panels: list[str] = []
    if alpha if alpha is not None else _has(ts, "alpha"):
        panels.append("alpha")
    panels += [key for key, (prefix, _) in VECTORS.items() if _has_vector(ts, prefix)]
    if "human_force_n" in ts.columns:
        panels.append("partner")
    if not panels:
        raise ValueError(
            "nothing to plot: timeseries has none of alpha, v_ee_*, v_adm_*, v_h_*, f_*, human_force_n"
        )

    fig = Figure(figsize=(10.0, 1.7 * len(panels) + 0.9), layout="constrained")
    axes = fig.subplots(len(panels), 1, sharex=True, squeeze=False)[:, 0]
    first_vector = True
    for ax, key in zip(axes, panels, strict=True):
        _shade_all(ax, ts)
        if key == "alpha":
            _plot_alpha(ax, ts)
        elif key == "partner":
            ax.plot(ts["t"], ts["human_force_n"], color="tab:orange", lw=1.0)
            ax.set_ylabel("partner\nforce [N]")
            ax.set_ylim(bottom=0.0)
        else:
            prefix, ylabel = VECTORS[key]
            _plot_vector(ax, ts, prefix, ylabel, legend=first_vector)
            first_vector = False
        ax.grid(True, lw=0.4, alpha=0.5)
    axes[-1].set_xlabel("t [s]")
    fig.suptitle(title)
    return _save(fig, path)


def comparison_figure(
    runs: Mapping[str, pd.DataFrame],
    path: str | Path,
    title: str,
    aci: Collection[str] | None = None,
) -> Path:
    r"""Controllers side by side, as in the paper's Figs. 4-7: one column per run.

    Rows: :math:`\alpha` (only in the ACI columns; the baselines report a constant),
    :math:`v_{ee}`, :math:`v_{adm}`, :math:`v_h`. Each row shares its y axis across columns
    so the controllers compare at a glance.

    Args:
        runs: Column title -> time series, in display order.
        path: PNG file to write (parent folders are created).
        title: Figure title.
        aci: Names of the runs that use the ACI (get an alpha panel). ``None`` (default):
            the names containing the word ``aci`` (``"aci"``, ``"ACI"``, ``"rope/aci"``).

    Returns:
        ``path``.
    """
    if not runs:
        raise ValueError("runs is empty: give at least one {name: timeseries}")
    for name, ts in runs.items():
        if "t" not in ts.columns:
            raise ValueError(f"run {name!r}: timeseries needs a 't' column (seconds) to plot against")
    names = list(runs)
    with_alpha = set(aci) if aci is not None else {n for n in names if _ACI_NAME.search(n.lower())}
    rows = (["alpha"] if any(n in with_alpha for n in names) else []) + ["v_ee", "v_adm", "v_h"]

    fig = Figure(figsize=(4.2 * len(names) + 0.8, 1.8 * len(rows) + 1.0), layout="constrained")
    axes = fig.subplots(len(rows), len(names), sharex="col", squeeze=False)
    for i, key in enumerate(rows):
        labelled = False  # the y label and tick labels go on the first drawn panel of the row
        for j, name in enumerate(names):
            ts, ax = runs[name], axes[i, j]
            if key == "alpha":
                if name not in with_alpha or not _has(ts, "alpha"):
                    ax.set_axis_off()
                    ax.text(0.5, 0.5, r"no $\alpha$", ha="center", va="center", transform=ax.transAxes,
                            color="0.5")
                    continue
                _shade_all(ax, ts)
                _plot_alpha(ax, ts)
            else:
                if j > 0:
                    ax.sharey(axes[i, 0])  # same scale across controllers
                prefix, ylabel = VECTORS[key]
                _shade_all(ax, ts)
                if _has_vector(ts, prefix):
                    _plot_vector(ax, ts, prefix, ylabel, legend=(key == "v_ee" and j == 0))
            ax.grid(True, lw=0.4, alpha=0.5)
            if labelled:
                ax.set_ylabel("")
                ax.tick_params(labelleft=False)
            labelled = True
    for j, name in enumerate(names):
        axes[0, j].set_title(name)
        axes[-1, j].set_xlabel("t [s]")
    fig.suptitle(title)
    return _save(fig, path)


ROTATION_ANGLES = {  # column -> (label, colour), panel (f) of Fig. 11
    "theta_h_t": (r"$\theta_h^t$", "tab:purple"),
    "theta_t_w": (r"$\theta_t^w$", "tab:blue"),
    "theta_h_w": (r"$\theta_h^w$", "tab:orange"),
}


def _threshold(ax: Axes, value: float, label: str) -> None:
    """Dashed lines at +-value (Alg. 1 compares magnitudes)."""
    for sign in (1.0, -1.0):
        ax.axhline(sign * value, color="k", lw=0.8, ls="--", label=label if sign > 0 else None)


def rotation_figure(
    timeseries: pd.DataFrame,
    path: str | Path,
    title: str,
    angle_threshold_rad: float,
    velocity_threshold_rad_s: float,
) -> Path:
    r"""One run with the panels of the paper's Fig. 11 (the rotation showcase), top to bottom:

    (a) :math:`\zeta`, (b) :math:`\alpha`, (c) :math:`v_{ee}`, (d) :math:`v_{adm}`,
    (e) :math:`v_h` (x red, y green, z blue), (f) :math:`\theta_h^t, \theta_t^w, \theta_h^w` with
    :math:`\pm` the angle threshold dashed, (g) :math:`\dot\theta_t^w` with :math:`\pm` the
    velocity threshold dashed. Grey bands mark the partner's sub-movements.

    Args:
        timeseries: A run's time series with the rotation columns (``theta_h_t`` ...).
        path: PNG file to write (parent folders are created).
        title: Figure title.
        angle_threshold_rad: Alg. 1's upper angle threshold (panel f).
        velocity_threshold_rad_s: Alg. 1's velocity threshold (panel g).

    Returns:
        ``path``.
    """
    needed = ["t", "zeta", "alpha", *ROTATION_ANGLES, "theta_t_w_dot"]
    needed += [f"{prefix}{a}" for prefix in ("v_ee_", "v_adm_", "v_h_") for a in "xyz"]
    missing = [c for c in needed if c not in timeseries.columns]
    if missing:
        raise ValueError(f"timeseries lacks column(s) {', '.join(missing)} for the rotation figure")
    ts = timeseries
    fig = Figure(figsize=(10.0, 12.5), layout="constrained")
    axes = fig.subplots(7, 1, sharex=True)
    for ax in axes:
        _shade_all(ax, ts)
        ax.grid(True, lw=0.4, alpha=0.5)
    axes[0].plot(ts["t"], ts["zeta"], color="tab:purple", lw=1.2)
    axes[0].set_ylim(-0.05, 1.05)
    axes[0].set_ylabel(r"(a) $\zeta$")
    _plot_alpha(axes[1], ts.drop(columns="zeta"))
    axes[1].set_ylabel(r"(b) $\alpha$")
    for ax, key, letter in zip(axes[2:5], ("v_ee", "v_adm", "v_h"), "cde", strict=True):
        prefix, ylabel = VECTORS[key]
        _plot_vector(ax, ts, prefix, f"({letter}) {ylabel}", legend=key == "v_ee")
    for column, (label, color) in ROTATION_ANGLES.items():
        axes[5].plot(ts["t"], ts[column], color=color, lw=1.0, label=label)
    _threshold(axes[5], angle_threshold_rad, "threshold")
    axes[5].set_ylabel("(f) yaw [rad]")
    axes[5].legend(loc="upper right", ncol=4, fontsize=8, frameon=False)
    axes[6].plot(ts["t"], ts["theta_t_w_dot"], color="tab:blue", lw=1.0, label=r"$\dot\theta_t^w$")
    _threshold(axes[6], velocity_threshold_rad_s, "threshold")
    axes[6].set_ylabel("(g) torso yaw\nrate [rad/s]")
    axes[6].legend(loc="upper right", ncol=2, fontsize=8, frameon=False)
    axes[-1].set_xlabel("t [s]")
    fig.suptitle(title)
    return _save(fig, path)
