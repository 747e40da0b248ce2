"""Trials on an existing Dask cluster (``aci study --scheduler ADDRESS``; the optional extra ``dask``).

Each trial is one task running :func:`aci_cli.batch._work` on a worker, as a local pool
process would. Workers need this package (the same version) and must see the study folder
at the same path (a shared disk): they write the trials' run folders, the client reads them.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

from ..batch import Job, ProgressBar, RunOutcome, _work
from ..config import ScenarioError

CONNECT_TIMEOUT_S = 10.0


def connect(address: str) -> Any:
    """A ``distributed.Client`` of the scheduler at ``address``.

    Raises:
        ScenarioError: dask.distributed is not installed, or no scheduler answers at ``address``.
    """
    try:
        from distributed import Client
    except ImportError:
        raise ScenarioError(
            "--scheduler", address,
            "dask.distributed is not installed; install the extra: pip install 'aci[dask]'",
        ) from None
    try:
        return Client(address, timeout=CONNECT_TIMEOUT_S, set_as_default=False)
    except (OSError, TimeoutError, ValueError) as exc:
        reason = (f"no Dask scheduler answers there within {CONNECT_TIMEOUT_S:g} s "
                  f"({type(exc).__name__}: {exc})")
        raise ScenarioError("--scheduler", address, reason) from None


def run_on_cluster(
    jobs: Sequence[Job], client: Any, bar: ProgressBar | None, command: list[str]
) -> list[RunOutcome]:
    """Every job's outcome, in the order of ``jobs``; the client stays open."""
    from distributed import as_completed

    outcomes: dict[int, RunOutcome] = {}
    futures: dict = {}
    try:
        for job in jobs:
            key = f"aci-trial-{job.index}-{job.run_dir.as_posix()}"
            futures[client.submit(_work, job, command, key=key, pure=False)] = job
        for future in as_completed(list(futures), loop=client.loop):
            job = futures[future]
            try:
                outcomes[job.index] = future.result()
            except Exception as exc:  # the worker itself died or lost the task
                outcomes[job.index] = RunOutcome(
                    job.scenario.name, job.scenario.controller.kind, job.run_dir, None,
                    f"Dask worker failed: {type(exc).__name__}: {exc}",
                )
            if bar:
                bar.update(len(outcomes) / len(jobs), f"{len(outcomes)}/{len(jobs)} trials")
    except BaseException:
        client.cancel(list(futures))
        raise
    return [outcomes[job.index] for job in jobs]
