"""Running co-carries: one (``run_one``) or every scenario x controller in parallel processes (``run_batch``).

A batch writes ``<out>/<scenario>/<controller>/`` per run (see :mod:`aci_cli.results`),
``<out>/summary.csv`` with one row per run, and ``<out>/<scenario>/comparison.png``.
Every input is validated before the first run starts. Runs go to a ``spawn`` process pool
(PyBullet and ``fork`` do not mix); ``jobs=1`` runs them one after another in this process.
"""

from __future__ import annotations

import ctypes
import math
import multiprocessing as mp
import os
import queue as queue_module
import re
import signal
import sys
import time
import traceback
import warnings
from collections.abc import Callable, Iterable, Iterator, Sequence
from concurrent.futures import FIRST_COMPLETED, Future, ProcessPoolExecutor, wait
from contextlib import contextmanager
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any, TextIO, get_args

import numpy as np
import pandas as pd

from aci_cli import config, results
from aci_cli.config import Scenario, ScenarioError

CONTROLLERS: tuple[str, ...] = get_args(config.ControllerConfig.model_fields["kind"].annotation)
SUMMARY = "summary.csv"
COMPARISON_FIGURE = "comparison.png"


# --- progress --------------------------------------------------------------------------------------


def _clock(seconds: float) -> str:
    if not math.isfinite(seconds):
        return "--:--"
    seconds = int(round(seconds))
    h, rest = divmod(seconds, 3600)
    m, s = divmod(rest, 60)
    return f"{h}:{m:02d}:{s:02d}" if h else f"{m}:{s:02d}"


class ProgressBar:
    """A one-line progress bar on stderr: ``label [#####-----]  50%  note  elapsed 0:03  ETA 0:03``.

    On a terminal it redraws in place (at most ``min_interval`` s apart); elsewhere (a log file,
    CI) it prints a line at every tenth of the way, so logs stay readable.
    """

    def __init__(
        self, label: str = "", stream: TextIO | None = None, width: int = 24, min_interval: float = 0.1
    ):
        self.label, self.width, self.min_interval = label, width, min_interval
        self.stream = stream if stream is not None else sys.stderr
        self.tty = bool(getattr(self.stream, "isatty", lambda: False)())
        self.start = time.monotonic()
        self._last_draw = -math.inf
        self._last_decile = -1
        self._fraction = 0.0
        self._note = ""
        self._closed = False

    def update(self, fraction: float, note: str = "") -> None:
        self._fraction = min(max(float(fraction), 0.0), 1.0)
        self._note = note
        now = time.monotonic()
        if self.tty:
            if now - self._last_draw >= self.min_interval or self._fraction >= 1.0:
                self._draw(end="\r")
                self._last_draw = now
        else:
            decile = int(self._fraction * 10 + 1e-9)
            if decile > self._last_decile:
                self._last_decile = decile
                self._draw(end="\n")

    def _draw(self, end: str) -> None:
        elapsed = time.monotonic() - self.start
        f = self._fraction
        eta = elapsed * (1.0 - f) / f if f > 1e-6 else math.inf
        filled = int(round(f * self.width))
        bar = "#" * filled + "-" * (self.width - filled)
        parts = [self.label, f"[{bar}]", f"{f * 100:3.0f}%", self._note, f"elapsed {_clock(elapsed)}"]
        if f < 1.0:
            parts.append(f"ETA {_clock(eta)}")
        line = "  ".join(p for p in parts if p)
        clear = "\x1b[K" if self.tty else ""
        self.stream.write(line + clear + end)
        self.stream.flush()

    def close(self) -> None:
        if self._closed:
            return
        self._closed = True
        if self.tty:
            self._draw(end="\n")
        elif self._fraction < 1.0 and self._last_decile < int(self._fraction * 10 + 1e-9):
            self._draw(end="\n")


# --- one run ---------------------------------------------------------------------------------------


def _flush_c_stdio() -> None:
    try:
        ctypes.CDLL(None).fflush(None)
    except (OSError, AttributeError, TypeError):
        pass


# In a batch worker, native chatter would only break the parent's progress bar: discard it.
_discard_native_stdout = False


@contextmanager
def native_stdout_to_stderr() -> Iterator[None]:
    """Send what native code prints to stdout (PyBullet's build time, its URDF notes) to stderr.

    Our own stdout stays clean for results and ``--json``.
    """
    try:
        sys.stdout.flush()
        saved = os.dup(1)
        if _discard_native_stdout:
            devnull = os.open(os.devnull, os.O_WRONLY)
            os.dup2(devnull, 1)
            os.close(devnull)
        else:
            os.dup2(2, 1)
    except (OSError, ValueError):
        yield
        return
    try:
        yield
    finally:
        _flush_c_stdio()
        os.dup2(saved, 1)
        os.close(saved)


@dataclass
class RunOutcome:
    """What a run left behind: its folder, its metrics (None if it failed) and the failure message."""

    scenario: str
    controller: str
    run_dir: Path
    metrics: dict[str, Any] | None = None
    failure: str | None = None
    extras: dict[str, Any] = field(default_factory=dict)

    @property
    def ok(self) -> bool:
        return self.failure is None

    def row(self) -> dict[str, Any]:
        """The summary.csv row: scenario, controller, every scalar metric, failure, run_dir."""
        row: dict[str, Any] = {"scenario": self.scenario, "controller": self.controller}
        for key, value in (self.metrics or {}).items():
            if key in row or key in ("failure", "run_dir"):
                continue
            if value is None or isinstance(value, bool | int | float | str | np.generic):
                row[key] = value.item() if isinstance(value, np.generic) else value
        row["failure"] = self.failure
        row["run_dir"] = str(self.run_dir)
        return row


def tool_travel_m(timeseries: pd.DataFrame) -> float:
    """How far the tool ever got from where it started [m] (the '5 cm' test of the extremities)."""
    cols = ["tool_x", "tool_y", "tool_z"]
    if timeseries.empty or not set(cols) <= set(timeseries.columns):
        return float("nan")
    xyz = timeseries[cols].to_numpy(dtype=float)
    return float(np.nanmax(np.linalg.norm(xyz - xyz[0], axis=1)))


def run_one(
    scenario: Scenario,
    run_dir: str | Path,
    *,
    gui: bool = False,
    progress: Callable[[float], None] | None = None,
    figure: bool = True,
    command: list[str] | None = None,
    frame: Callable | None = None,
) -> RunOutcome:
    """Simulate one scenario, compute its metrics and write its folder (``frame``: runner.run's hook).

    A simulation failure (``RunResult.failure``) is an outcome, not an exception: the folder gets
    ``failure.json``. An exception from the runner or the metrics is written to ``failure.json``
    as well (with its traceback) and then re-raised.
    """
    run_dir = Path(run_dir)
    name, kind = scenario.name, scenario.controller.kind
    try:
        with native_stdout_to_stderr():
            from aci_cli.analysis.metrics import compute_metrics
            from aci_cli.sim import runner

            result = runner.run(scenario, gui=gui, progress=progress, frame=frame)
    except BaseException as exc:
        write_crash(run_dir, scenario, exc, command=command)
        raise
    if result.failure:
        results.write_run(run_dir, scenario, result, None, figure=figure, command=command)
        return RunOutcome(name, kind, run_dir, None, result.failure)
    try:
        metrics = dict(compute_metrics(result, scenario))
    except Exception as exc:
        failed = replace(result, failure=f"computing the metrics failed: {type(exc).__name__}: {exc}")
        results.write_run(run_dir, scenario, failed, None, figure=figure, command=command)
        raise
    metrics.setdefault("tool_travel_m", tool_travel_m(result.timeseries))
    results.write_run(run_dir, scenario, result, metrics, figure=figure, command=command)
    return RunOutcome(name, kind, run_dir, metrics, None)


def write_crash(
    run_dir: Path, scenario: Scenario, exc: BaseException, command: list[str] | None = None
) -> None:
    """Leave a crashed run's folder with its scenario and a failure.json (never a metrics.json)."""
    try:
        run_dir.mkdir(parents=True, exist_ok=True)
        (run_dir / results.METRICS).unlink(missing_ok=True)
        results.write_scenario(run_dir / results.SCENARIO, scenario, results.run_meta(scenario, command))
        message = "interrupted" if isinstance(exc, KeyboardInterrupt) else f"{type(exc).__name__}: {exc}"
        results._write_json_atomic(
            run_dir / results.FAILURE,
            {"failure": message, "traceback": traceback.format_exception(exc)},
        )
    except Exception:  # never mask the original error
        pass


# --- inputs ----------------------------------------------------------------------------------------


@dataclass(frozen=True)
class Job:
    index: int
    file: str
    scenario: Scenario
    run_dir: Path
    figure: bool = True  # draw the run's plots/run.png

    @property
    def label(self) -> str:
        return f"{self.scenario.name}/{self.scenario.controller.kind}"


def parse_controllers(value: str | Iterable[str] | None, source: str = "--controllers") -> list[str]:
    """``"aci,admittance"`` or a list -> checked, de-duplicated controller names (all when empty)."""
    if value is None:
        return list(CONTROLLERS)
    items = value.split(",") if isinstance(value, str) else [p for v in value for p in str(v).split(",")]
    names = [p.strip() for p in items if p.strip()]
    if not names:
        return list(CONTROLLERS)
    for name in names:
        if name not in CONTROLLERS:
            choices = ", ".join(CONTROLLERS)
            reason = f"unknown controller {name!r}; choose from {choices}"
            raise ScenarioError(source, "controller.kind", reason)
    return list(dict.fromkeys(names))


def safe_name(name: str) -> str:
    """A scenario name as a folder name."""
    cleaned = re.sub(r"[^A-Za-z0-9._-]+", "_", name).strip("._")
    return cleaned or "scenario"


def prepare(
    files: Sequence[str | Path],
    controllers: Sequence[str],
    overrides: Sequence[str],
    out_dir: str | Path,
) -> list[Job]:
    """Load and validate every (file, controller) before anything runs; ScenarioError on bad input."""
    if not files:
        raise ScenarioError("aci batch", "", "no scenario files given")
    controllers = parse_controllers(list(controllers))
    out = Path(out_dir)
    jobs: list[Job] = []
    seen: dict[str, str] = {}
    for file in files:
        base = config.load(file, list(overrides))
        folder = safe_name(base.name)
        if folder in seen and seen[folder] != str(file):
            raise ScenarioError(
                file, "name", f"{base.name!r} is also the name of {seen[folder]}; their results would collide"
            )
        if folder in seen:
            continue  # the same file twice: run it once
        seen[folder] = str(file)
        for controller in controllers:
            scenario = config.load(file, [*overrides, f"controller.kind={controller}"])
            jobs.append(Job(len(jobs), str(file), scenario, out / folder / controller))
    return jobs


# --- the pool --------------------------------------------------------------------------------------

# Share of a run's progress that is the simulation; the rest is metrics, files and the figure.
SIM_SHARE = 0.9

_progress_queue: Any = None


def _init_worker(progress_queue: Any) -> None:
    global _progress_queue, _discard_native_stdout
    _progress_queue = progress_queue
    _discard_native_stdout = True
    signal.signal(signal.SIGINT, signal.SIG_IGN)  # the parent handles Ctrl-C and stops the pool


def _work(job: Job, command: list[str]) -> RunOutcome:
    """One run in a worker process (of the pool or of a Dask cluster): never raises, the error
    becomes the outcome's failure."""
    last = [-1.0]

    def report(fraction: float) -> None:
        if _progress_queue is not None and (fraction - last[0] >= 0.005 or fraction >= 1.0):
            last[0] = fraction
            _progress_queue.put((job.index, fraction))

    try:
        return run_one(job.scenario, job.run_dir, progress=report, figure=job.figure, command=command)
    except Exception as exc:
        return RunOutcome(
            job.scenario.name, job.scenario.controller.kind, job.run_dir, None,
            f"{type(exc).__name__}: {exc}",
        )


def _terminate(executor: ProcessPoolExecutor) -> None:
    processes = getattr(executor, "_processes", None) or {}
    executor.shutdown(wait=False, cancel_futures=True)
    for proc in list(processes.values()):
        if proc.is_alive():
            proc.terminate()


def _run_serial(
    jobs: list[Job], bar: ProgressBar | None, command: list[str], noun: str = "runs"
) -> list[RunOutcome]:
    outcomes: list[RunOutcome] = []
    n = len(jobs)
    for i, job in enumerate(jobs):
        def report(fraction: float, i: int = i, job: Job = job) -> None:
            if bar:
                bar.update((i + SIM_SHARE * fraction) / n, f"{i}/{n} {noun}  {job.label}")

        try:
            outcomes.append(
                run_one(job.scenario, job.run_dir, progress=report, figure=job.figure, command=command)
            )
        except Exception as exc:
            outcomes.append(
                RunOutcome(job.scenario.name, job.scenario.controller.kind, job.run_dir, None,
                           f"{type(exc).__name__}: {exc}")
            )
        if bar:
            bar.update((i + 1) / n, f"{i + 1}/{n} {noun}")
    return outcomes


def _run_pool(
    jobs: list[Job], workers: int, bar: ProgressBar | None, command: list[str], noun: str = "runs"
) -> list[RunOutcome]:
    ctx = mp.get_context("spawn")
    progress_queue = ctx.Queue()
    fractions = [0.0] * len(jobs)
    outcomes: dict[int, RunOutcome] = {}
    n = len(jobs)
    # One BLAS thread per worker: the workers already fill the cores.
    for var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
        os.environ.setdefault(var, "1")
    executor = ProcessPoolExecutor(
        max_workers=workers, mp_context=ctx, initializer=_init_worker, initargs=(progress_queue,)
    )
    try:
        futures: dict[Future, Job] = {executor.submit(_work, job, command): job for job in jobs}
        pending = set(futures)
        while pending:
            done, pending = wait(pending, timeout=0.25, return_when=FIRST_COMPLETED)
            for future in done:
                job = futures[future]
                try:
                    outcomes[job.index] = future.result()
                except Exception as exc:  # the worker process itself died
                    outcomes[job.index] = RunOutcome(
                        job.scenario.name, job.scenario.controller.kind, job.run_dir, None,
                        f"worker process failed: {type(exc).__name__}: {exc}",
                    )
                fractions[job.index] = 1.0
            while True:
                try:
                    index, fraction = progress_queue.get_nowait()
                except queue_module.Empty:
                    break
                if index not in outcomes:
                    fractions[index] = max(fractions[index], SIM_SHARE * fraction)
            if bar:
                bar.update(sum(fractions) / n, f"{len(outcomes)}/{n} {noun}")
    except BaseException:
        _terminate(executor)
        raise
    executor.shutdown(wait=True)
    progress_queue.close()
    return [outcomes[job.index] for job in jobs]


def run_jobs(
    jobs: list[Job], workers: int, bar: ProgressBar | None, command: list[str], noun: str = "runs"
) -> list[RunOutcome]:
    """Every job's outcome, in the order of ``jobs``: one after another here for one worker, else in
    a ``spawn`` pool of ``workers`` processes."""
    if workers <= 1 or len(jobs) <= 1:
        return _run_serial(jobs, bar, command, noun)
    return _run_pool(jobs, min(workers, len(jobs)), bar, command, noun)


def comparison_figures(outcomes: Sequence[RunOutcome], out_dir: Path) -> list[Path]:
    """``<out>/<scenario>/comparison.png`` for every scenario with at least one time series."""
    from aci_cli.analysis import plots

    written: list[Path] = []
    by_scenario: dict[str, dict[str, pd.DataFrame]] = {}
    for outcome in outcomes:
        ts = outcome.run_dir / results.TIMESERIES
        if ts.is_file():
            by_scenario.setdefault(outcome.scenario, {})[outcome.controller] = pd.read_csv(ts)
    for name, runs in by_scenario.items():
        path = out_dir / safe_name(name) / COMPARISON_FIGURE
        try:
            plots.comparison_figure(runs, path, name)
            written.append(path)
        except Exception as exc:
            warnings.warn(f"{path}: figure not written: {exc}", RuntimeWarning, stacklevel=2)
    return written


def run_batch(
    files: Sequence[str | Path],
    controllers: Sequence[str] | str | None,
    overrides: Sequence[str],
    jobs: int | None,
    out_dir: str | Path,
    progress: bool = True,
    *,
    command: list[str] | None = None,
) -> pd.DataFrame:
    """Every scenario with every controller; returns (and writes) the summary, one row per run.

    Raises ScenarioError before any run when an input is bad. A run that fails stays in the
    summary with its ``failure`` message; the others carry on.
    """
    controllers = parse_controllers(controllers)
    out = Path(out_dir)
    batch = prepare(files, controllers, overrides, out)
    out.mkdir(parents=True, exist_ok=True)
    command = list(sys.argv) if command is None else command
    workers = max(1, min(jobs or os.cpu_count() or 1, len(batch)))
    bar = ProgressBar(f"batch {len(batch)} runs x{workers}") if progress else None
    try:
        outcomes = run_jobs(batch, workers, bar, command)
    finally:
        if bar:
            bar.close()
    summary = pd.DataFrame([o.row() for o in outcomes])
    summary.to_csv(out / SUMMARY, index=False)
    try:
        comparison_figures(outcomes, out)
    except ImportError as exc:
        warnings.warn(f"comparison figures not written: {exc}", RuntimeWarning, stacklevel=2)
    return summary
