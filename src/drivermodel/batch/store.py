"""The result store of a batch: one folder per run, their status, and the summary table.

Layout of a batch's output folder::

    <out>/batch.toml          a copy of the batch file
    <out>/plan.json           run id -> labels and overrides, in batch order
    <out>/runs/<run_id>/      one run folder each (see :mod:`drivermodel.sim.run`)
    <out>/summary.parquet     one row per run of the batch (and summary.csv)
    <out>/.batch.lock         held by the one batch writing the folder (see ``batch_lock``)

A run folder is written in a temporary folder beside its final place and renamed into place
(``os.replace``), so it is either complete or absent; a folder whose ``summary.json`` says
"ok" or "collision" is finished and never recomputed, "failed" is recomputed on request.
The batch-level files (``summary.parquet``, ``summary.csv``, ``plan.json``, ``batch.toml``)
are written the same way: into a temporary file, renamed over the old one.
"""

from __future__ import annotations

import io
import json
import os
import re
import shutil
import uuid
from pathlib import Path
from typing import TYPE_CHECKING, Any

from drivermodel.errors import InputError
from drivermodel.io import atomic_write_bytes, read_json
from drivermodel.sim.run_folder import (
    DAMAGED,
    LABEL_FIELDS,
    RUNS_DIR,
    SUMMARY_FIELDS,
    batch_run_dir,
    check_run_id,
    field_kind,
    is_kind,
    wrong_field,
)

if TYPE_CHECKING:  # pandas is imported where a table is made (batch files load without it)
    import pandas as pd

#: statuses of finished runs (a collision is a result, not an error)
FINISHED = ("ok", "collision")

#: the summary table's own columns beside a run's summary fields
STORE_FIELDS = ("run_dir", "metrics_error")
#: the summary-table columns a batch axis may not be named (its label would take their place):
#: every field of a run's summary (``drivermodel.sim.run_folder.SUMMARY_FIELDS``, and the
#: ``pet_<zone>`` / ``ego_entered_<zone>`` ones, see :func:`reserved`) except those describing
#: the driver a run was given (``LABEL_FIELDS``: phenotype, coupling, ...), and the store's own
RESERVED = frozenset(SUMMARY_FIELDS.keys() - LABEL_FIELDS | set(STORE_FIELDS))


def reserved(name: str) -> bool:
    """Whether a batch axis (a label column of the summary table) may not be called ``name``:
    a column of :data:`RESERVED`, a per-zone field (``pet_<zone>``), a dotted field of one."""
    if name in RESERVED:
        return True
    if name not in LABEL_FIELDS and field_kind(name) is not None:
        return True
    return any(name.startswith(f + ".") for f in RESERVED)


def run_status(runs_dir: Path, run_id: str) -> str | None:
    """The recorded status of a run, or None if it has no (readable) run folder."""
    try:
        path = runs_dir / check_run_id(run_id, runs_dir) / "summary.json"
        status = read_json(path, "run summary").get("status")
    except InputError:  # missing, not a regular file, too large, not a JSON object
        return None
    return status if isinstance(status, str) else None


LOCK_NAME = ".batch.lock"


def batch_lock(out: Path) -> Any:
    """The lock of a batch folder, held: one writer per folder. A second batch on the same
    folder is refused with an :class:`InputError` (exit 2) while the first runs. The lock is
    an OS file lock (``filelock``): it goes with the process that holds it, however it ends."""
    from filelock import FileLock, Timeout

    lock = FileLock(str(out / LOCK_NAME), timeout=0)
    try:
        lock.acquire()
    except Timeout:
        raise InputError(
            None,
            "--out",
            str(out),
            "a batch folder no other batch is writing (another drivermodel batch holds "
            f"{out / LOCK_NAME}: wait for it to finish, or give another --out)",
        ) from None
    return lock


#: the pid in a temporary run folder's name: ``.<run_id>.tmp-<pid>`` or ``...tmp-<pid>-<hex>``
_TMP_PID = re.compile(r"\.tmp-(\d+)(?:-[0-9a-f]+)?$")


def _pid_alive(pid: int) -> bool:
    if pid == os.getpid():
        return False  # ours: from an earlier call in this process, finished or failed
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        return True
    return True


def clean_stale(runs_dir: Path) -> list[str]:
    """Remove temporary folders left by an interrupted batch (hidden ``.*tmp-*``/``.*old-*``).

    Called under the batch lock, so no other batch writes here; a temporary folder whose
    name carries the pid of a process still alive on this machine (a worker of an earlier,
    killed batch finishing its run) is kept, and so is one in an unknown format.
    """
    removed: list[str] = []
    if not runs_dir.is_dir():
        return removed
    for p in runs_dir.iterdir():
        if not p.name.startswith("."):
            continue
        if ".old-" in p.name:  # set aside by publish_run_folder, already replaced
            shutil.rmtree(p, ignore_errors=True)
            removed.append(p.name)
        elif ".tmp-" in p.name:
            m = _TMP_PID.search(p.name)
            if m is None or _pid_alive(int(m.group(1))):
                continue
            shutil.rmtree(p, ignore_errors=True)
            removed.append(p.name)
    return removed


#: a key that ``drivermodel.metrics.compute_run_metrics`` always returns
_METRIC_KEY = "swing_width"


def ensure_metrics(run_dir: Path, summary: dict[str, Any]) -> dict[str, Any]:
    """The run's metrics: from its summary if the run computed them, else from (or written
    to) ``metrics.json`` beside it, computed from the run's files. ``{}`` for unfinished
    runs; ``{"metrics_error": message}`` if the files cannot be read."""
    if summary.get("status") not in FINISHED or _METRIC_KEY in summary:
        return {}
    path = run_dir / "metrics.json"
    if path.exists():
        try:
            return read_json(path, "run's metrics")
        except InputError:
            pass  # damaged: computed again
    from drivermodel.metrics import metrics_from_run_dir

    try:
        metrics = metrics_from_run_dir(run_dir)
    except InputError as err:  # a file missing or damaged: which, and what is wrong
        return {"metrics_error": err.one_line()[:500]}
    except Exception as err:  # a broken run folder must not break the table
        return {"metrics_error": f"{type(err).__name__}: {err}".splitlines()[0]}
    # non-finite values as JSON null/strings would be ambiguous: keep them as floats
    tmp = run_dir / f".metrics.json.tmp-{uuid.uuid4().hex[:8]}"
    tmp.write_text(json.dumps(metrics, allow_nan=True))
    os.replace(tmp, path)
    return metrics


def _flat(summary: dict[str, Any], prefix: str = "") -> dict[str, Any]:
    out: dict[str, Any] = {}
    for k, v in summary.items():
        if isinstance(v, dict):
            out |= _flat(v, f"{prefix}{k}.")
        elif isinstance(v, list):
            out[f"{prefix}{k}"] = json.dumps(v)
        else:
            out[f"{prefix}{k}"] = v
    return out


#: the fields of a damaged run's summary kept in its row: which run it is, not what it measured
_IDENTITY = ("scenario", "seed", "driver", "network")


def summary_table(out: Path, plan: list[dict[str, Any]]) -> pd.DataFrame:
    """One row per planned run: its labels, then its ``summary.json`` (nested keys dotted) and
    its metrics (see :func:`ensure_metrics`).

    Batch labels (e.g. a ``phenotype`` level of the batch) take precedence over a summary
    field of the same name (only the driver's descriptions can be one: ``reserved``); runs
    without a folder yet get status "missing", runs whose ``summary.json`` holds a value of the
    wrong kind (``run_folder.wrong_field``) status "damaged" with a message naming it.
    """
    rows = []
    for entry in plan:
        run_id = entry["run_id"]
        path = batch_run_dir(out, run_id, out / "plan.json") / "summary.json"
        if not path.exists():
            raw = {"run_id": run_id, "status": "missing"}
        else:
            try:
                raw = read_json(path, "run summary")
            except InputError as err:  # empty, truncated, not JSON, not an object, a FIFO
                message = err.one_line().replace(str(path), f"{RUNS_DIR}/{run_id}/summary.json")
                raw = {"run_id": run_id, "status": DAMAGED, "message": message[:500]}
        bad = wrong_field(raw)
        if bad is not None:  # e.g. collision_sumo = "no": not read as anything
            field_, value, words = bad
            message = f"{RUNS_DIR}/{run_id}/summary.json: {field_} = {value!r}: {words}"
            # what says which run it is stays (its group in the report), nothing it measured
            known = {
                k: raw[k]
                for k in _IDENTITY
                if k in raw and k != field_ and is_kind(raw[k], SUMMARY_FIELDS[k])
            }
            raw = {"run_id": run_id, **known, "status": DAMAGED, "message": message[:500]}
        metrics = ensure_metrics(path.parent, raw)
        # the run's own values first; ours where it has none (JSON has no inf: a run's
        # summary may hold null for "never", which our metrics keep as inf)
        summary = _flat(raw | {k: v for k, v in metrics.items() if raw.get(k) is None})
        rel = f"{RUNS_DIR}/{run_id}"
        rows.append({"run_id": run_id, **summary, **entry["labels"], "run_dir": rel})
    import pandas as pd

    df = pd.DataFrame(rows)
    for col in df.columns:
        # a column mixing numbers and None/str would not round-trip through Parquet
        if df[col].dtype == object:
            kinds = {type(v) for v in df[col] if v is not None and v == v}
            if str in kinds and len(kinds) > 1:
                df[col] = [None if v is None else str(v) for v in df[col]]
            elif kinds and kinds <= {int, float}:
                df[col] = pd.to_numeric(df[col])
    return df


def write_summary(out: Path, plan: list[dict[str, Any]]) -> pd.DataFrame:
    """Write ``summary.parquet`` and ``summary.csv`` of a batch, each atomically (a full disk
    or a kill leaves the old file, never a truncated one); returns the table."""
    df = summary_table(out, plan)
    buf = io.BytesIO()
    df.to_parquet(buf, index=False)
    atomic_write_bytes(out / "summary.parquet", buf.getvalue())
    atomic_write_bytes(out / "summary.csv", df.to_csv(index=False).encode("utf-8"))
    return df


def read_plan(out: Path) -> list[dict[str, Any]]:
    """The plan of a batch folder (``plan.json``), or an :class:`InputError` if it is damaged."""
    path = out / "plan.json"
    plan = read_json(path, "plan of a batch folder, written by drivermodel batch", kind=list)
    ok = isinstance(plan, list) and all(
        isinstance(e, dict)
        and isinstance(e.get("run_id"), str)
        and isinstance(e.get("labels", {}), dict)
        for e in plan
    )
    if not ok:
        raise InputError(path, "", None, "a list of {run_id, labels, overrides} entries")
    seen: set[str] = set()
    for i, e in enumerate(plan):
        check_run_id(e["run_id"], path, f"[{i}].run_id")  # a folder inside runs/, no path
        for key in e.get("labels", {}):
            if reserved(key):
                accepted = "a label that is not a field of the run's summary"
                raise InputError(path, f"[{i}].labels", key, accepted)
        if e["run_id"] in seen:
            accepted = "each run once (a plan written by drivermodel batch)"
            raise InputError(path, f"[{i}].run_id", e["run_id"], accepted)
        seen.add(e["run_id"])
        e.setdefault("labels", {})
    return plan


def check_same_batch(out: Path, plan: list[dict[str, Any]], batch_text: bytes) -> None:
    """An :class:`InputError` on ``--out`` if ``out`` holds another batch than ``plan`` (its
    ``plan.json`` lists other runs, or without a plan its ``batch.toml`` is another file): a
    folder holds one batch, which the same batch file resumes. Reads only."""
    why = None
    if (out / "plan.json").exists():
        old = read_plan(out)
        if old != json.loads(json.dumps(plan, default=str)):
            ours = {e["run_id"] for e in plan}
            other = next((e["run_id"] for e in old if e["run_id"] not in ours), None)
            why = f"its plan.json lists other runs{f', e.g. {other}' if other else ''}"
    elif (out / "batch.toml").exists():
        from drivermodel.io import read_bytes

        if read_bytes(out / "batch.toml", "batch file") != batch_text:
            why = "its batch.toml is another batch file"
    if why is not None:
        raise InputError(
            None,
            "--out",
            str(out),
            f"a new folder, or this batch's own folder to resume it ({out} holds another "
            f"batch: {why}; give another --out, or resume that batch with the batch file that "
            f"wrote it, copied to {out / 'batch.toml'})",
        )


def rebuild_summary(out: Path) -> pd.DataFrame:
    """Rebuild ``summary.parquet`` and ``summary.csv`` from ``plan.json`` and the run folders
    (``drivermodel report --rebuild``), under the batch lock; a damaged plan is refused
    before anything is written."""
    read_plan(out)
    lock = batch_lock(out)
    try:
        return write_summary(out, read_plan(out))
    finally:
        lock.release()
