"""The report's links to each run's viewer (:mod:`drivermodel.view`).

``drivermodel report DIR --views`` writes one viewer per finished run into the report folder
(``views/<run_id>.html``, so the report folder stays self-contained when it is copied); the
report then lists every run, and the runs behind each conflict, with a link to its viewer.
Without ``--views`` the links point to viewers written before, where they exist.
"""

from __future__ import annotations

import html
import math
import os
from pathlib import Path

import pandas as pd

from drivermodel.errors import InputError
from drivermodel.metrics.outcome import collided, collision_text, shown_status
from drivermodel.report.batch_folder import FINISHED as FINISHED  # re-exported
from drivermodel.report.batch_folder import finished_runs, lost_control, run_folder
from drivermodel.sim.run_folder import check_run_id

VIEWS_DIR = "views"
#: the lost-control table's headers (its field names would not fit a 1280 px page)
LOST_LABELS = {
    "control_lost_reason": "criterion",
    "control_lost_time": "at [s]",
    "max_abs_lateral_offset": "max offset [m]",
    "qp_fallback_longest": "longest QP spell [s]",
}


def view_file(report_dir: Path, run_id: str) -> Path:
    """Where the report keeps the viewer of a run (``run_id`` checked: a plain name)."""
    return report_dir / VIEWS_DIR / f"{check_run_id(run_id, None)}.html"


def write_views(batch_dir: Path, df: pd.DataFrame, report_dir: Path) -> dict[str, str]:
    """Write the viewer of every finished run of a batch; returns run_id -> problem for the runs
    whose folder could not be read (their viewer is not written, the others are)."""
    from drivermodel.view import write_view

    problems: dict[str, str] = {}
    for row in finished_runs(df).itertuples():
        run_dir = run_folder(batch_dir, row.run_id, getattr(row, "run_dir", None))
        try:
            write_view(run_dir, view_file(report_dir, str(row.run_id)))
        except InputError as err:
            problems[str(row.run_id)] = err.one_line()
    return problems


def view_links(df: pd.DataFrame, report_dir: Path) -> dict[str, str]:
    """run_id -> the link (relative to the report folder) of each run's existing viewer."""
    out = {}
    for run_id in df["run_id"].astype(str):
        path = view_file(report_dir, run_id)
        if path.is_file():
            out[run_id] = os.path.relpath(path, report_dir).replace(os.sep, "/")
    return out


def _cell(v: object) -> str:
    if isinstance(v, float):
        return "-" if math.isnan(v) else ("none" if math.isinf(v) else f"{v:.2f}")
    return html.escape(str(v))


def _table(
    rows: pd.DataFrame, cols: list[str], links: dict[str, str], labels: dict[str, str] | None = None
) -> str:
    """Rows with their viewer links; a column's header is its name or its ``labels`` entry."""
    cols = [c for c in cols if c in rows.columns]
    names = [(labels or {}).get(c, c) for c in cols[1:]]
    head = "".join(f"<th>{html.escape(c)}</th>" for c in ["run", *names, "viewer"])
    body = []
    for _, r in rows.iterrows():
        run_id = str(r["run_id"])
        link = links.get(run_id)
        view = f'<a href="{html.escape(link)}">view</a>' if link else "-"
        cells = "".join(f"<td>{_cell(r[c])}</td>" for c in cols)
        body.append(f"<tr>{cells}<td>{view}</td></tr>")
    return f"<table><tr>{head}</tr>{''.join(body)}</table>"


def runs_section(
    df: pd.DataFrame, report_dir: Path, group_cols: list[str], problems: dict[str, str]
) -> list[str]:
    """HTML parts: the runs behind each conflict (collision, or PET below the metrics'
    ``pet_critical``), then every run, each with a link to its viewer."""
    from drivermodel.metrics.params import MetricParams

    links = view_links(df, report_dir)
    # the status as every consumer shows it (drivermodel.metrics.outcome): control_lost for a
    # run that lost the car
    records = df.to_dict("records")
    # the one collision answer (drivermodel.metrics.outcome.collided), shown in words
    hit = pd.Series([collided(r) for r in records], index=df.index, dtype=bool)
    df = df.assign(
        outcome=[shown_status(r) for r in records],
        collision=[collision_text(r) for r in records],
    )
    cols = [
        "run_id",
        *group_cols,
        "seed",
        "outcome",
        "collision",
        "min_pet",
        "min_ttc",
        "accepted_gap_tta",
    ]
    pet = pd.to_numeric(df.get("min_pet", pd.Series(float("nan"), index=df.index)))
    lost = lost_control(df)
    conflict = df[(hit | (pet < MetricParams().pet_critical)) & ~lost]
    parts = []
    if lost.any():
        parts += [
            "<h2>Lost control: the runs behind it</h2>",
            f"<p>{int(lost.sum())} runs lost the car (counted apart from the rates; the first "
            "criterion and when).</p>",
            _table(
                df[lost],
                [
                    "run_id",
                    *group_cols,
                    "seed",
                    "outcome",
                    "control_lost_reason",
                    "control_lost_time",
                    "max_abs_lateral_offset",
                    "qp_fallback_longest",
                ],
                links,
                LOST_LABELS,
            ),
        ]
    parts.append("<h2>Conflicts: the runs behind them</h2>")
    if len(conflict):
        parts.append(
            f"<p>{len(conflict)} runs with a collision or a PET below "
            f"{MetricParams().pet_critical} s (of the runs that kept the car).</p>"
        )
        parts.append(_table(conflict, cols, links))
    else:
        parts.append("<p>No run with a collision or a PET below the critical value.</p>")
    parts.append("<h2>Runs</h2>")
    if not links:
        parts.append(
            "<p>No viewers yet: <code>drivermodel report DIR --views</code> writes one "
            "animated viewer per run into the report folder.</p>"
        )
    parts.append(_table(df, cols, links))
    if problems:
        parts.append(
            "<p>Viewers not written: "
            + "; ".join(html.escape(f"{k}: {v}") for k, v in sorted(problems.items()))
            + "</p>"
        )
    return parts
