"""Every gap offered to the ego while it waited at the stop line, accepted or rejected.

Derived from a run's time series only (``timeseries.parquet``: ``t``, ``phase``, ``go``,
``gap_foe``, ``gap_tta``; ``path_s`` and ``speed`` for the arrival). Definitions:

- The ego **arrives** at ``t_arrive`` (:func:`drivermodel.metrics.decision.decision_metrics`:
  stopped within ``stop_tol`` of its stop line). The **judging window** runs from ``t_arrive``
  to the go sample (included), or to the end of the waiting phase if it never went.
- The driver judges one conflicting road user at a time, ``gap_foe`` (the first to reach a
  conflict zone of the ego's turn, :mod:`drivermodel.traffic.perception`). A **spell** is a
  maximal run of window samples with the same non-empty ``gap_foe``.
- An **offered gap** is a foe's last spell in the window (a foe that is overtaken as the
  judged one, say by a faster foe from the other side, and judged again later offers one gap,
  as it was last offered). Its **size** is ``gap_tta`` [s] at the first sample of that spell:
  the time the driver had, from the moment it became the judged gap (or from the arrival), to
  the foe's arrival at the conflict zone. The first spell at the arrival is a **lag** (the
  remainder of a gap already running when the ego arrived), the later ones are **gaps** (they
  start when the previous foe passed); traffic engineers pool both for critical-gap estimation
  when, as here, drivers judge them alike (Troutbeck 1992 uses gaps and lags of a driver
  together; Raff 1950 used lags).
- **Accepted**: the offered gap whose foe was the judged one at the go sample. Its size is the
  spell's start TTA as above; ``accepted_gap_tta`` of the summary is the smaller TTA left at the
  go itself, kept here as ``tta_at_go``. A go with no foe judged (``gap_foe`` empty) accepts an
  open road: recorded as an offered gap of infinite size ("no conflicting traffic"); it says
  nothing about the critical gap and the estimators count it apart.
- **Rejected**: every other offered gap whose spell ended before the go (the foe passed, or
  stopped being the first to arrive). A spell still running at the end of a run without a go is
  **censored** (neither accepted nor rejected).
- Spells whose TTA is not finite (a judged foe with no time to arrival, e.g. stopped) are not
  offered gaps; their number is kept as ``n_no_tta``.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd

from drivermodel.errors import InputError
from drivermodel.metrics.decision import decision_metrics
from drivermodel.metrics.params import MetricParams
from drivermodel.metrics.run_metrics import clean_timeseries
from drivermodel.report.batch_folder import finished_runs, run_folder

GAP_COLUMNS = ("foe", "kind", "t_start", "t_end", "size", "tta_at_go", "outcome")


@dataclass(frozen=True)
class RunGaps:
    """The offered gaps of one run (one row each, ``GAP_COLUMNS``) and its counts."""

    gaps: pd.DataFrame  # outcome: "accepted" / "rejected" / "censored"; size [s]
    went: bool
    open_road: bool  # went with no conflicting road user judged (an infinite gap)
    n_no_tta: int  # spells of a judged foe without a finite TTA (left out)


def offered_gaps(
    timeseries: pd.DataFrame, geometry: dict, params: MetricParams | None = None
) -> RunGaps:
    """The gaps offered to the ego while it waited at the stop line (module docstring)."""
    p = params or MetricParams()
    ts = clean_timeseries(timeseries)
    empty = pd.DataFrame(columns=list(GAP_COLUMNS))
    if ts.empty or "gap_foe" not in ts or "gap_tta" not in ts:
        return RunGaps(empty, False, False, 0)
    t_arrive = float(decision_metrics(ts, pd.DataFrame(), geometry, p)["t_arrive"])
    t = ts["t"].to_numpy(float)
    go = ts["go"].to_numpy(bool)
    waiting = ts["phase"].astype(str).to_numpy() == "waiting"
    i_go = int(np.argmax(go)) if go.any() else None
    in_window = (t >= t_arrive) & (
        waiting | (np.arange(len(t)) == (i_go if i_go is not None else -1))
    )
    if i_go is not None:
        in_window &= np.arange(len(t)) <= i_go
    idx = np.flatnonzero(in_window)
    if len(idx) == 0:
        return RunGaps(empty, i_go is not None, False, 0)
    foe = ts["gap_foe"].to_numpy(str)[idx]
    tta = ts["gap_tta"].to_numpy(float)[idx]
    tw = t[idx]
    # spells: maximal runs of equal gap_foe
    starts = np.flatnonzero(np.r_[True, foe[1:] != foe[:-1]])
    ends = np.r_[starts[1:] - 1, len(foe) - 1]
    last: dict[str, tuple[int, int, int]] = {}  # foe -> (spell number, start, end)
    for k, (s, e) in enumerate(zip(starts, ends, strict=True)):
        if foe[s]:
            last[foe[s]] = (k, s, e)
    went = i_go is not None
    accepted_foe = foe[-1] if went else None
    rows, n_no_tta = [], 0
    for name, (k, s, e) in last.items():
        size = float(tta[s])
        if not np.isfinite(size):
            n_no_tta += 1
            continue
        if went and name == accepted_foe:
            outcome = "accepted"
        elif e == len(foe) - 1 and not went:
            outcome = "censored"
        else:
            outcome = "rejected"
        rows.append(
            {
                "foe": name,
                "kind": "lag" if k == 0 else "gap",
                "t_start": float(tw[s]),
                "t_end": float(tw[e]),
                "size": size,
                "tta_at_go": float(tta[-1]) if outcome == "accepted" else np.nan,
                "outcome": outcome,
            }
        )
    open_road = bool(went and accepted_foe == "")
    if open_road:
        k = len(starts) - 1
        rows.append(
            {
                "foe": "",
                "kind": "lag" if k == 0 else "gap",
                "t_start": float(tw[starts[-1]]),
                "t_end": float(tw[-1]),
                "size": np.inf,
                "tta_at_go": np.inf,
                "outcome": "accepted",
            }
        )
    gaps = pd.DataFrame(rows, columns=list(GAP_COLUMNS)).sort_values("t_start", kind="stable")
    return RunGaps(gaps.reset_index(drop=True), went, open_road, n_no_tta)


def batch_gaps(batch_dir: Path, summary: pd.DataFrame, group_cols: list[str]) -> pd.DataFrame:
    """Offered gaps of every finished run of a batch: one row per gap, with the run's id,
    seed and group columns. Runs whose time series cannot be read are left out (their count is
    in the ``attrs["unreadable"]`` of the result)."""
    from drivermodel.sim.run_files import read_geometry, read_trace

    done = finished_runs(summary)
    frames, unreadable = [], 0
    for _, row in done.iterrows():
        run = run_folder(Path(batch_dir), row["run_id"], row.get("run_dir"))
        try:
            ts = read_trace(run, "timeseries.parquet")
            geometry = read_geometry(run)
        except InputError:
            unreadable += 1
            continue
        g = offered_gaps(ts, geometry).gaps
        if g.empty:
            continue
        g = g.assign(run_id=row["run_id"], seed=row.get("seed"))
        for c in group_cols:
            g[c] = row[c]
        frames.append(g)
    cols = [*GAP_COLUMNS, "run_id", "seed", *group_cols]
    out = pd.concat(frames, ignore_index=True) if frames else pd.DataFrame(columns=cols)
    out.attrs["unreadable"] = unreadable
    return out


def driver_gaps(gaps: pd.DataFrame) -> pd.DataFrame:
    """Per run (driver): its accepted gap a [s] and largest rejected gap r [s] (0 if it
    rejected none), the form of Troutbeck's (1992) likelihood. Runs without an accepted gap
    are left out; an open road has a = inf (the estimators leave it out)."""
    rows = []
    for run_id, g in gaps.groupby("run_id", sort=True):
        acc = g.loc[g["outcome"] == "accepted", "size"].to_numpy(float)
        if len(acc) == 0:
            continue
        rej = g.loc[g["outcome"] == "rejected", "size"].to_numpy(float)
        rows.append(
            {
                "run_id": run_id,
                "accepted": float(acc[0]),
                "max_rejected": float(rej.max()) if len(rej) else 0.0,
                "n_rejected": len(rej),
            }
        )
    return pd.DataFrame(rows, columns=["run_id", "accepted", "max_rejected", "n_rejected"])
