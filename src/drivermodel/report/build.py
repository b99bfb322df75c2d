"""``build_report``: the tables, figures and one self-contained HTML report of a batch.

The batch folder is read and checked by :mod:`drivermodel.report.batch_folder`, the tables are
computed here (:mod:`~drivermodel.report.tables`, :mod:`~drivermodel.report.compare`,
:mod:`~drivermodel.report.gap_tables`) and the page is made by :mod:`drivermodel.report.page`.
"""

from __future__ import annotations

import dataclasses
import os
import shutil
import uuid
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from drivermodel.errors import InputError
from drivermodel.io import writable_folder
from drivermodel.metrics.thresholds import SafetyThresholds
from drivermodel.report.batch_folder import (
    damaged_runs,
    read_batch_folder,
    resolve_thresholds,
    risk_runs,
)
from drivermodel.report.compare import factor_independent, paired_comparisons
from drivermodel.report.figures import acceptance_figure, ecdf_figure, trajectory_figure
from drivermodel.report.gap_tables import critical_gap_table, hcm_reference, merge_identical
from drivermodel.report.gaps import batch_gaps
from drivermodel.report.out_folder import check_out, mark
from drivermodel.report.page import PageContent, render_page, summary_table
from drivermodel.report.tables import group_columns, metrics_table, rates_table
from drivermodel.report.views import VIEWS_DIR, runs_section, write_views
from drivermodel.sim.run_files import RUN_FILES
from drivermodel.sim.run_folder import publish_run_folder

__all__ = [
    "RUN_FILES",
    "Report",
    "build",
    "build_report",
    "damaged_runs",
    "read_batch_folder",
    "resolve_thresholds",
]


@dataclass(frozen=True)
class Report:
    """What ``build_report`` wrote and the numbers of its summary table."""

    html: Path
    summary: pd.DataFrame  # per group: runs, rates, critical gap, wait (the top table)
    rates: pd.DataFrame  # rates.csv, one row per group, in the order of summary
    thresholds: SafetyThresholds
    #: run_id -> what is wrong with the folder of a finished run (missing, unreadable file)
    damaged: dict[str, str] = dataclasses.field(default_factory=dict)


def build_report(batch_dir: str | Path, out: str | Path | None = None, **options: Any) -> Path:
    """Write ``metrics.csv``, ``rates.csv``, ``critical_gaps.csv``, ``comparisons.csv``,
    ``offered_gaps.csv``, ``fig_*.png`` and ``report.html`` for a batch; returns the HTML.

    ``options``: :func:`build`'s (``seed``, ``thresholds``, ``n_boot``, ``n_boot_gaps``,
    ``views``).
    """
    return build(batch_dir, out, **options).html


def build(
    batch_dir: str | Path,
    out: str | Path | None = None,
    seed: int = 0,
    thresholds: SafetyThresholds | None = None,
    n_boot: int = 2000,
    # 1000: percentile intervals need ~1000 resamples for stable ends (Efron & Tibshirani
    # 1993, ch. 19); at 400 an at-bound fit's upper end moved by 0.06 s with the seed
    n_boot_gaps: int = 1000,
    views: bool = False,
) -> Report:
    """:func:`build_report`, returning the :class:`Report` (HTML path and summary numbers).

    ``batch_dir`` holds ``summary.parquet`` (written by ``drivermodel batch``); the report goes
    to ``out`` (default ``<batch_dir>/report``), which must be new, empty or a report folder
    this function wrote holding nothing else (:mod:`drivermodel.report.out_folder`). ``seed``
    seeds every bootstrap, so the same batch gives the same report; ``n_boot`` resamples
    behind each interval of a measure or a paired difference, ``n_boot_gaps`` behind each
    critical gap's. ``thresholds`` default to
    the batch file's ``[report.thresholds]`` over :class:`SafetyThresholds`. ``views``: also
    write each finished run's viewer (``views/<run_id>.html``,
    :mod:`drivermodel.report.views`), linked from the report.
    """
    batch_dir = Path(batch_dir)
    if type(seed) is not int or seed < 0:
        raise InputError(None, "--seed", seed, "an integer >= 0")
    df, axes = read_batch_folder(batch_dir)
    t = thresholds if thresholds is not None else resolve_thresholds(batch_dir)
    final = Path(out) if out is not None else batch_dir / "report"
    check_out(final)  # replaces only a report folder it wrote, holding only what it wrote
    writable_folder(final.parent, "--out")
    # built in a temporary folder beside the final one (relative links stay the same) and
    # renamed into place: a failure or a kill leaves the old report, never half a new one
    work = final.parent / f".{final.name}.tmp-{os.getpid()}-{uuid.uuid4().hex[:8]}"
    work.mkdir()
    try:
        old_views = final / VIEWS_DIR
        if not views and old_views.is_dir():  # keep the viewers written before
            shutil.copytree(old_views, work / VIEWS_DIR)
        report = _write(batch_dir, df, axes, work, seed, t, n_boot, n_boot_gaps, views)
        mark(work)
        publish_run_folder(work, final)
    except BaseException:
        shutil.rmtree(work, ignore_errors=True)
        raise
    return dataclasses.replace(report, html=final / report.html.name)


def _write(
    batch_dir: Path,
    df: pd.DataFrame,
    axes: list[str],
    out: Path,
    seed: int,
    t: SafetyThresholds,
    n_boot: int,
    n_boot_gaps: int,
    views: bool,
) -> Report:
    """Write the report of a batch's summary table ``df`` into the folder ``out``."""
    # one generator per table, spawned from the seed: a measure added to one table does not
    # move the bootstrap draws of the others (the critical gaps' intervals)
    rng_metrics, rng_pairs, rng_gaps = (
        np.random.default_rng(s) for s in np.random.SeedSequence(seed).spawn(3)
    )
    cols = group_columns(df, axes)
    # the runs whose folders fail their readers are listed, and their traces not read
    damaged = damaged_runs(batch_dir, df)
    readable = df[~df["run_id"].astype(str).isin(damaged)]
    done = risk_runs(df)  # finished and kept the car: the runs of the rates and the ECDFs
    # a column with one value (e.g. one scenario) groups nothing: keep it out of the labels
    shown = [c for c in cols if df[c].nunique(dropna=False) > 1] or cols[:1]

    metrics = metrics_table(df, rng_metrics, n_boot, cols=cols, min_n=t.min_n)
    rates = rates_table(df, t, cols=cols)
    comps = [
        paired_comparisons(df, f, cols, rng_pairs, t, n_boot)
        for f in ("coupling", "phenotype")
        if f in cols
    ]
    comps = [c for c in comps if not c.empty]
    comparisons = pd.concat(comps, ignore_index=True) if comps else pd.DataFrame()
    coupling_free = (
        factor_independent(comparisons[comparisons["factor"] == "coupling"])
        if not comparisons.empty
        else set()
    )
    gaps = batch_gaps(batch_dir, readable, cols)
    gaps_merged = merge_identical(gaps, cols)
    hcm, hcm_text = hcm_reference(batch_dir, readable)
    cg, curves = (
        critical_gap_table(gaps_merged, cols, rng_gaps, hcm, n_boot_gaps, shown)
        if not gaps.empty
        else (pd.DataFrame(), [])
    )
    metrics.to_csv(out / "metrics.csv", index=False)
    rates.to_csv(out / "rates.csv", index=False)
    comparisons.to_csv(out / "comparisons.csv", index=False)
    cg.to_csv(out / "critical_gaps.csv", index=False)
    gaps.to_csv(out / "offered_gaps.csv", index=False)

    figures: list[tuple[Path, str]] = []
    for col, xl, lines, nan_never, caption in _ecdfs(t, "min_ttc_path" in done.columns):
        f = ecdf_figure(done, col, xl, out / f"fig_{col}.png", shown, lines, nan_never)
        if f is not None:
            figures.append((f, caption))
    acc_fig = acceptance_figure(curves, out / "fig_acceptance.png") if curves else None
    chosen = None
    if "min_pet" in done and len(done):
        pet = pd.to_numeric(done["min_pet"], errors="coerce")
        if np.isfinite(pet).any():
            chosen = str(done.loc[pet.idxmin(), "run_id"])
    traj = trajectory_figure(batch_dir, readable, out / "fig_trajectories.png", shown, chosen)

    summary, summary_rows = summary_table(rates, cg, metrics, cols, shown, t, n_boot_gaps)
    # each run (and the runs behind each conflict) linked to its viewer
    problems = write_views(batch_dir, df, out) if views else {}
    page = PageContent(
        batch_dir=batch_dir,
        df=df,
        cols=cols,
        shown=shown,
        t=t,
        n_boot_gaps=n_boot_gaps,
        metrics=metrics,
        rates=rates,
        comps=comps,
        coupling_free=coupling_free,
        cg=cg,
        hcm_text=hcm_text,
        summary_rows=summary_rows,
        figures=figures,
        acc_fig=acc_fig,
        traj=traj,
        chosen=chosen,
        damaged=damaged,
        runs_html=runs_section(df, out, cols, problems),
    )
    path = out / "report.html"
    path.write_text(render_page(page))
    return Report(path, summary, rates, t, damaged)


def _ecdfs(
    t: SafetyThresholds, path_ttc: bool = True
) -> list[tuple[str, str, dict[str, float], bool, str]]:
    """The ECDF figures: (summary column, axis label, threshold lines, whether a missing value
    counts as never, caption). ``path_ttc``: the table has ``min_ttc_path`` (the low-TTC
    rate's measure, else ``min_ttc``)."""
    ttc_ecdf = (
        (
            "min_ttc_path",
            "minimum TTC along the paths [s]",
            {f"TTC {t.ttc:g} s": t.ttc},
            False,
            "Minimum time to collision of the conflict events, each road user predicted along "
            "its own path at its speed and acceleration. Runs never on a collision course "
            "count as never; the height at the line is the low-TTC rate.",
        )
        if path_ttc
        else (
            "min_ttc",
            "minimum TTC [s]",
            {f"TTC {t.ttc:g} s": t.ttc},
            False,
            "Minimum time to collision after the go. Runs never on a collision course count as "
            "never; the height at the line is the low-TTC rate.",
        )
    )
    return [
        (
            "wait_time",
            "wait at the stop line [s]",
            {f"stall {t.stall_window:g} s": t.stall_window},
            True,
            "Wait from stopping at the line to the go. A driver that never went counts as never "
            "(the curve ends below 1 by the share that stalled). Read across at the stall line: "
            "the share that went within it.",
        ),
        (
            "min_pet",
            "minimum PET [s]",
            {
                f"serious {t.pet_serious:g} s": t.pet_serious,
                f"conflict {t.pet_conflict:g} s": t.pet_conflict,
            },
            False,
            "Minimum post-encroachment time per run, over the conflict areas of paths that "
            "cross or merge (the overlap of the two swept footprints). Runs where no road "
            "user's path met the ego's have no PET and count as never, so the height of a curve "
            "at a threshold line is that group's conflict rate in the table above; PET 0 means "
            "the ego and a foe were in one conflict area at the same time.",
        ),
        ttc_ecdf,
        (
            "accepted_gap_tta",
            "accepted gap, TTA at the go [s]",
            {f"unsafe {t.unsafe_gap_line:g} s": t.unsafe_gap_line},
            True,
            "Time to arrival of the judged foe at the moment of the go. An open road (no "
            "conflicting traffic) and a driver that never went count as never.",
        ),
        (
            "swing_width",
            "swing width [m]",
            {},
            False,
            "Swing width of the turn per run (how far the path bulges outward); curves to the "
            "right swing wider.",
        ),
    ]
