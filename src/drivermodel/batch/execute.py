"""Run a batch on Dask distributed: resumable, failure-tolerant, with progress and a summary.

By default a :class:`distributed.LocalCluster` of process workers with one thread each is
started (libsumo allows one simulation per process), as many as the machine has cores (or
``workers``), never more than runs to do. ``scheduler`` connects to an existing cluster
instead (e.g. one started by dask-jobqueue on SLURM); its workers must see ``out`` on a shared
file system and have drivermodel installed.

Every run is submitted as one task. A run that fails inside records status "failed" itself
(``run_scenario`` never raises); one that raises anyway is recorded as failed by the task; a
run whose worker dies is re-queued by the scheduler on another worker up to
``allowed_failures`` times, then recorded as failed by the client. None of them stops the
batch.

One batch writes a folder at a time: :func:`run_batch` holds the folder's lock
(:func:`drivermodel.batch.store.batch_lock`) from before its first write to after its summary,
and a second batch on the same folder is refused (exit 2) rather than running runs twice or
deleting the first's temporary folders. A folder holds one batch: a batch on a folder that
holds another (its ``plan.json`` lists other runs) is refused too, before anything is written
(:func:`drivermodel.batch.store.check_same_batch`); the same batch file resumes it. Nothing is
written before the output folder, the lock and (with ``scheduler``) the scheduler's address
have been checked.
"""

from __future__ import annotations

import contextlib
import json
import logging
import os
import socket
import time
import traceback
from collections.abc import Callable, Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from distributed.diagnostics.plugin import WorkerPlugin

from drivermodel.batch.spec import Batch
from drivermodel.batch.store import (
    FINISHED,
    batch_lock,
    check_same_batch,
    clean_stale,
    ensure_metrics,
    run_status,
    write_summary,
)
from drivermodel.errors import InputError
from drivermodel.io import atomic_write_bytes, atomic_write_text, read_bytes, writable_folder
from drivermodel.scenario import Scenario
from drivermodel.sim.run_folder import RUNS_DIR, write_failed_run

RunFn = Callable[[Scenario, Path], Any]  # (scenario, runs_dir) -> RunResult-like


@dataclass(frozen=True)
class BatchResult:
    """What a batch did: counts, the ids it ran, and where the summary table is."""

    out: Path
    n_runs: int  # runs in the batch
    skipped: tuple[str, ...]  # finished before (or failed, without retry_failed)
    executed: tuple[str, ...]  # run ids executed now, in completion order
    failed: tuple[str, ...]  # run ids whose status is "failed" at the end
    wall_time_s: float  # [s] the whole call, cluster start included
    cluster_start_s: float  # [s] starting (or connecting to) the cluster, workers warmed up
    execution_s: float  # [s] from the first submission to the last result
    task_wall_s: float  # [s] sum over the executed tasks of their time inside the worker
    task_cpu_s: float  # [s] sum of the CPU time the tasks' processes got (contention check)
    summary_path: Path


def default_workers() -> int:
    """The cores this process may use."""
    try:
        return len(os.sched_getaffinity(0))
    except AttributeError:  # pragma: no cover - not on Linux
        return os.cpu_count() or 1


def execute_run(scenario: Scenario, runs_dir: str, run_fn: RunFn | None = None) -> dict[str, Any]:
    """One task: run a scenario into ``runs_dir``; a raised error is recorded as "failed".

    Idempotent: a run whose folder is already finished is not run again (Dask recomputes a
    task whose result was lost with a dead worker, even after it completed).
    """
    runs = Path(runs_dir)
    t0, c0 = time.perf_counter(), time.process_time()
    run_id = scenario.run_id()
    done = run_status(runs, run_id)
    if done in FINISHED:
        return {
            "run_id": run_id,
            "status": done,
            "message": "already finished",
            "wall_time_s": 0.0,
            "cpu_time_s": 0.0,
            "pid": os.getpid(),
        }
    try:
        if run_fn is None:
            from drivermodel.sim import run_scenario as run_fn
        result = run_fn(scenario, runs)
        status, message = result.status, result.message
        if status in FINISHED:  # the metrics in parallel too, if the run did not add them
            ensure_metrics(runs / run_id, {"status": status, **getattr(result, "summary", {})})
    except Exception as err:  # the batch goes on; the run folder says what happened
        message = f"{type(err).__name__}: {err}"
        write_failed_run(runs, scenario, message, traceback.format_exc())
        status = "failed"
    return {
        "run_id": run_id,
        "status": status,
        "message": message,
        "wall_time_s": time.perf_counter() - t0,
        "cpu_time_s": time.process_time() - c0,  # [s] of this worker process
        "pid": os.getpid(),
    }


class WarmUp(WorkerPlugin):
    """A Dask worker plugin: each worker runs :func:`drivermodel.sim.run.warm_up` as it joins.

    A worker's first run would otherwise pay the imports and numba's kernel loading (~1.3 s);
    done at start-up, this is part of the cluster's start-up time, and every run costs the same
    whichever worker takes it.
    """

    name = "drivermodel-warm-up"

    def setup(self, worker: Any) -> None:
        from drivermodel.sim.run import warm_up

        warm_up()


def check_scheduler(address: str, timeout: float = 5.0) -> None:
    """An :class:`InputError` on ``--scheduler`` unless ``address`` is a Dask scheduler that
    answers within ``timeout`` [s]: a well-formed ``tcp://host:port`` (or ``tls://``) whose
    TCP connection opens and, for ``tcp://``, which answers Dask's ``identity`` request as a
    scheduler. A silent service (which would keep ``Client`` waiting for ever), another
    protocol (an SSH banner read as a frame length) or a Dask worker is refused in one line,
    before the batch writes anything."""
    from urllib.parse import urlsplit

    accepted = "a Dask scheduler address tcp://host:port"
    try:
        parts = urlsplit(address if "://" in address else f"tcp://{address}")
        scheme, host, port = parts.scheme, parts.hostname, parts.port
    except ValueError:  # e.g. "tcp://[::1" or a port beyond 65535
        raise InputError(None, "--scheduler", address, accepted) from None
    if scheme not in ("tcp", "tls") or not host or not port:
        raise InputError(None, "--scheduler", address, accepted)
    try:
        socket.create_connection((host, port), timeout=timeout).close()
    except OSError as err:
        why = err.strerror or type(err).__name__
        raise InputError(
            None, "--scheduler", address, f"a running Dask scheduler (cannot connect: {why})"
        ) from None
    if scheme != "tcp":  # TLS needs the cluster's certificates: Client checks the rest
        return
    from concurrent.futures import ThreadPoolExecutor
    from concurrent.futures import TimeoutError as FutureTimeout

    with ThreadPoolExecutor(1) as pool:  # its own event loop, whatever runs in this thread
        job = pool.submit(_identity, f"tcp://{host}:{port}", timeout)
        try:
            identity = job.result(timeout + 1.0)
        except (FutureTimeout, TimeoutError):
            why = f"no answer within {timeout:g} s"
        except Exception as err:  # MemoryError, ...: another protocol's bytes as a frame
            why = f"not a Dask scheduler's answer: {type(err).__name__}"
        else:
            kind = identity.get("type") if isinstance(identity, dict) else None
            why = None if kind == "Scheduler" else f"it says it is a {kind or 'something else'}"
    if why is not None:
        raise InputError(None, "--scheduler", address, f"a running Dask scheduler ({why})")


def _identity(address: str, timeout: float) -> Any:
    """Dask's ``identity`` answer of the server at ``address`` (in a new event loop)."""
    import asyncio

    async def ask() -> Any:
        from distributed.comm import connect

        comm = await connect(address, timeout=timeout)
        try:
            await comm.write({"op": "identity"})
            return await comm.read()
        finally:
            comm.abort()

    return asyncio.run(asyncio.wait_for(ask(), timeout))


@contextlib.contextmanager
def _workers_ignore_sigint() -> Iterator[None]:
    """SIGINT ignored while the local cluster's worker processes are spawned, which keep that
    disposition: a Ctrl-C (sent to the whole foreground process group) then reaches only this
    process, which closes the cluster and says "interrupted" in one line, instead of every
    worker printing its KeyboardInterrupt traceback. (A Ctrl-C during the cluster's start-up,
    about a second, is lost.) Only in the main thread, where signal handlers are set."""
    import signal
    import threading

    if threading.current_thread() is not threading.main_thread():
        yield
        return
    old = signal.signal(signal.SIGINT, signal.SIG_IGN)
    try:
        yield
    finally:
        signal.signal(signal.SIGINT, old)


def plan_entries(batch: Batch) -> list[dict[str, Any]]:
    return [{"run_id": r.run_id, "labels": r.labels, "overrides": r.overrides} for r in batch.runs]


def run_batch(
    batch: Batch,
    out: str | Path,
    *,
    workers: int | None = None,
    scheduler: str | None = None,
    retry_failed: bool = False,
    progress: bool = True,
    allowed_failures: int = 3,
    run_fn: RunFn | None = None,
) -> BatchResult:
    """Run every unfinished run of ``batch`` into ``out`` and write its summary table.

    ``run_fn`` replaces :func:`drivermodel.sim.run_scenario` (tests only; it must pickle).
    ``allowed_failures``: how often a run may take its worker down before it is recorded as
    failed (only for the local cluster; an external scheduler uses its own setting).
    """
    t_start = time.perf_counter()
    out = Path(out)
    if scheduler is not None:
        check_scheduler(scheduler)
    batch_text = read_bytes(batch.file, "batch file")
    existed = out.exists()
    if existed and out.is_dir():  # another batch's folder: refused before anything is written
        check_same_batch(out, plan_entries(batch), batch_text)
    writable_folder(out)
    try:
        lock = batch_lock(out)
    except InputError:
        if not existed:
            out.rmdir()
        raise
    try:
        return _run_locked(
            batch, out, t_start, batch_text, workers, scheduler, retry_failed, progress,
            allowed_failures, run_fn,
        )  # fmt: skip
    finally:
        lock.release()


def _run_locked(
    batch: Batch,
    out: Path,
    t_start: float,
    batch_text: bytes,
    workers: int | None,
    scheduler: str | None,
    retry_failed: bool,
    progress: bool,
    allowed_failures: int,
    run_fn: RunFn | None,
) -> BatchResult:
    plan = plan_entries(batch)
    check_same_batch(out, plan, batch_text)  # again, under the lock: no batch started since
    runs_dir = out / RUNS_DIR
    runs_dir.mkdir(parents=True, exist_ok=True)
    clean_stale(runs_dir)
    atomic_write_bytes(out / "batch.toml", batch_text)
    atomic_write_text(out / "plan.json", json.dumps(plan, indent=1, default=str))

    todo, skipped = [], []
    for spec in batch.runs:
        status = run_status(runs_dir, spec.run_id)
        if status in FINISHED or (status == "failed" and not retry_failed):
            skipped.append(spec.run_id)
        else:
            todo.append(spec)

    results: list[dict[str, Any]] = []  # what each executed task returned, in completion order
    clock = {"start": 0.0, "execution": 0.0}  # [s] filled in by _run_on_dask
    try:
        if todo:
            _run_on_dask(
                todo, runs_dir, workers, scheduler, progress, allowed_failures, run_fn,
                n_total=len(batch.runs), results=results, clock=clock,
            )  # fmt: skip
    finally:
        if scheduler is None:  # the local cluster is closed: a killed worker's folder is stale
            clean_stale(runs_dir)
        table = write_summary(out, plan)
    failed = tuple(table.loc[table["status"] == "failed", "run_id"])
    return BatchResult(
        out=out,
        n_runs=len(batch.runs),
        skipped=tuple(skipped),
        executed=tuple(r["run_id"] for r in results),
        failed=failed,
        wall_time_s=time.perf_counter() - t_start,
        cluster_start_s=clock["start"],
        execution_s=clock["execution"],
        task_wall_s=float(sum(r["wall_time_s"] for r in results)),
        task_cpu_s=float(sum(r["cpu_time_s"] for r in results)),
        summary_path=out / "summary.parquet",
    )


def _run_on_dask(
    todo: list,
    runs_dir: Path,
    workers: int | None,
    scheduler: str | None,
    progress: bool,
    allowed_failures: int,
    run_fn: RunFn | None,
    *,
    n_total: int,
    results: list[dict[str, Any]],
    clock: dict[str, float],
) -> None:
    """Submit the runs and follow them to the end.

    Sets ``clock["start"]``, the cluster's start-up, and ``clock["execution"]``, from the first
    submission to the last result [s] (the cluster's shutdown is in neither).
    """
    import dask
    from distributed import Client, LocalCluster, as_completed
    from tqdm import tqdm

    t0 = time.perf_counter()
    cluster = None
    if scheduler is None:
        n = max(1, min(workers or default_workers(), len(todo)))
        config = {
            "distributed.scheduler.allowed-failures": allowed_failures,
            # one task per single-thread worker at a time: a worker that dies takes only its
            # own run with it, and long runs balance better than with tasks queued on workers
            "distributed.scheduler.worker-saturation": 1.0,
        }
        from distributed.security import Security

        with dask.config.set(config), _workers_ignore_sigint():
            cluster = LocalCluster(
                # TLS with certificates made for this cluster alone: no other process on the
                # machine can connect to it and run code in its workers (~0.5 s of start-up)
                security=Security.temporary(),
                n_workers=n,
                threads_per_worker=1,
                processes=True,
                dashboard_address=None,
                worker_dashboard_address=None,
                # the scheduler's HTTP routes on a free local port: on its default 8787, taken
                # by another cluster, it warned on stderr ("Port 8787 is already in use")
                scheduler_kwargs={"dashboard_address": "127.0.0.1:0"},
                silence_logs=logging.CRITICAL,  # failures are recorded in the run folders
            )
        client = Client(cluster)
    else:
        client = Client(scheduler, timeout=30)
    client.register_plugin(WarmUp())  # also on workers that join later
    clock["start"] = time.perf_counter() - t0
    bar = tqdm(
        total=n_total,
        initial=n_total - len(todo),
        desc="runs",
        unit="run",
        disable=not progress,
        dynamic_ncols=True,
    )
    n_failed = 0
    t_submit = time.perf_counter()
    try:
        by_key, futures = {}, []
        for spec in todo:
            fut = client.submit(
                execute_run, spec.scenario, str(runs_dir), run_fn, key=f"run-{spec.run_id}"
            )
            by_key[fut.key] = spec
            futures.append(fut)
        remaining = len(todo)
        bar.set_postfix(done=0, failed=0, remaining=remaining)
        for fut in as_completed(futures):
            spec = by_key[fut.key]
            try:
                done = fut.result()
            except Exception as err:  # KilledWorker, or an error outside the task's guard
                message = f"{type(err).__name__}: {err}"
                write_failed_run(runs_dir, spec.scenario, message, message)
                done = {"run_id": spec.run_id, "status": "failed", "message": message,
                        "wall_time_s": 0.0, "cpu_time_s": 0.0}  # fmt: skip
            fut.release()  # forget the result, so a later worker death does not recompute it
            results.append(done)
            n_failed += done["status"] == "failed"
            remaining -= 1
            bar.set_postfix(
                done=len(results) - n_failed, failed=n_failed, remaining=remaining, refresh=False
            )
            bar.update(1)
        clock["execution"] = time.perf_counter() - t_submit
    finally:
        bar.close()
        client.close()
        if cluster is not None:
            cluster.close()
