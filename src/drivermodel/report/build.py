"""``build_report``: the tables, figures and one self-contained HTML report of a batch."""

from __future__ import annotations

import dataclasses
import html
import os
import shutil
import uuid
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd

from drivermodel.errors import InputError
from drivermodel.io import read_toml, writable_folder
from drivermodel.metrics.thresholds import SafetyThresholds, thresholds_from
from drivermodel.report.compare import factor_independent, paired_comparisons
from drivermodel.report.figures import acceptance_figure, ecdf_figure, trajectory_figure
from drivermodel.report.gap_tables import critical_gap_table, hcm_reference, merge_identical
from drivermodel.report.gaps import batch_gaps
from drivermodel.report.html_parts import (
    CSS,
    ci_cell,
    comparison_table,
    critical_gap_cell,
    figure_html,
    fmt,
    group_label_html,
    html_table,
    metric_rows,
    rate_cell,
)
from drivermodel.report.tables import (
    EVENTS,
    METRICS,
    group_columns,
    label,
    metrics_table,
    rates_table,
)
from drivermodel.report.views import VIEWS_DIR, runs_section, write_views
from drivermodel.sim.run_folder import publish_run_folder


@dataclass(frozen=True)
class Report:
    """What ``build_report`` wrote and the numbers of its summary table."""

    html: Path
    summary: pd.DataFrame  # per group: runs, rates, critical gap, wait (the top table)
    rates: pd.DataFrame  # rates.csv, one row per group, in the order of summary
    thresholds: SafetyThresholds
    #: run_id -> what is wrong with the folder of a finished run (missing, unreadable file)
    damaged: dict[str, str] = dataclasses.field(default_factory=dict)


def _batch_thresholds(batch_dir: Path) -> tuple[SafetyThresholds, str | None]:
    file = batch_dir / "batch.toml"
    if not file.exists():
        return SafetyThresholds(), None
    data = read_toml(file, "batch file (the copy drivermodel batch keeps in its folder)")
    report = data.get("report") or {}
    over = report.get("thresholds") if isinstance(report, dict) else None
    return thresholds_from(over, file), str(file) if over else None


def resolve_thresholds(
    batch_dir: Path, overrides: dict[str, object] | None = None
) -> SafetyThresholds:
    """The batch file's ``[report.thresholds]`` (from ``batch.toml`` in the batch folder), then
    ``overrides`` (the report command's ``--threshold``) on top."""
    base, _ = _batch_thresholds(batch_dir)
    return thresholds_from(overrides, None, "--threshold ", base)


def _cg_lookup(cg: pd.DataFrame, row: pd.Series, cols: list[str]) -> pd.Series | None:
    """The critical-gap row of a group (its coupling may be merged as "weak = strong")."""
    if cg.empty:
        return None
    m = np.ones(len(cg), bool)
    for c in cols:
        v = cg[c].astype(str)
        m &= (v == str(row[c])).to_numpy() | (
            v.str.split(" = ").apply(lambda s, x=str(row[c]): x in s).to_numpy()
            if c == "coupling"
            else False
        )
    return cg[m].iloc[0] if m.any() else None


def build_report(
    batch_dir: str | Path,
    out: str | Path | None = None,
    seed: int = 0,
    thresholds: SafetyThresholds | None = None,
    n_boot: int = 2000,
    n_boot_gaps: int = 400,
    views: bool = False,
) -> Path:
    """Write ``metrics.csv``, ``rates.csv``, ``critical_gaps.csv``, ``comparisons.csv``,
    ``offered_gaps.csv``, ``fig_*.png`` and ``report.html`` for a batch; returns the HTML.

    ``batch_dir`` holds ``summary.parquet`` (written by ``drivermodel batch``); the report goes
    to ``out`` (default ``<batch_dir>/report``). ``seed`` seeds every bootstrap, so the same
    batch gives the same report. ``thresholds`` default to the batch file's
    ``[report.thresholds]`` over :class:`SafetyThresholds`. ``views``: also write each
    finished run's viewer (``views/<run_id>.html``, :mod:`drivermodel.report.views`), linked
    from the report.
    """
    return build(batch_dir, out, seed, thresholds, n_boot, n_boot_gaps, views).html


def build(
    batch_dir: str | Path,
    out: str | Path | None = None,
    seed: int = 0,
    thresholds: SafetyThresholds | None = None,
    n_boot: int = 2000,
    n_boot_gaps: int = 400,
    views: bool = False,
) -> Report:
    """:func:`build_report`, returning the :class:`Report` (HTML path and summary numbers)."""
    batch_dir = Path(batch_dir)
    if type(seed) is not int or seed < 0:
        raise InputError(None, "--seed", seed, "an integer >= 0")
    df, axes = read_batch_folder(batch_dir)
    t = thresholds if thresholds is not None else resolve_thresholds(batch_dir)
    final = Path(out) if out is not None else batch_dir / "report"
    if final.exists() and (
        not final.is_dir() or (any(final.iterdir()) and not (final / "report.html").exists())
    ):
        raise InputError(
            None, "--out", str(final), "a new folder, an empty one or an earlier report folder"
        )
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
        publish_run_folder(work, final)
    except BaseException:
        shutil.rmtree(work, ignore_errors=True)
        raise
    return dataclasses.replace(report, html=final / report.html.name)


def read_batch_folder(batch_dir: Path) -> tuple[pd.DataFrame, list[str]]:
    """The summary table and the label axes of a batch folder; an :class:`InputError` naming
    the damaged file (and how to rebuild the summary) if one cannot be read."""
    table = batch_dir / "summary.parquet"
    if not batch_dir.is_dir():
        raise InputError(batch_dir, "", None, "a batch folder written by drivermodel batch")
    if not table.is_file():
        accepted = "a batch folder written by drivermodel batch"
        raise InputError(batch_dir, "summary.parquet", str(table), accepted)
    rebuild = f"rebuild it from the run folders: drivermodel report --rebuild {batch_dir}"
    try:
        df = pd.read_parquet(table)
    except Exception as err:  # ArrowInvalid, OSError, ...: whatever a damaged file raises
        why = str(err).splitlines()[0][:120] if str(err) else type(err).__name__
        raise InputError(table, "", None, f"a readable summary table ({why}); {rebuild}") from None
    missing = [c for c in ("run_id", "status") if c not in df.columns]
    if missing:
        raise InputError(table, "", None, f"a summary table with columns {missing} ({rebuild})")
    axes: list[str] = []
    if (batch_dir / "plan.json").exists():
        from drivermodel.batch.store import read_plan

        axes = list(dict.fromkeys(k for e in read_plan(batch_dir) for k in e["labels"]))
    return df, axes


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
    rng = np.random.default_rng(seed)
    cols = group_columns(df, axes)
    done = df[df["status"].isin(["ok", "collision"])]
    # a column with one value (e.g. one scenario) groups nothing: keep it out of the labels
    shown = [c for c in cols if df[c].nunique(dropna=False) > 1] or cols[:1]

    metrics = metrics_table(df, rng, n_boot, cols=cols, min_n=t.min_n)
    rates = rates_table(df, t, cols=cols)
    comps = [
        paired_comparisons(df, f, cols, rng, t, n_boot)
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
    gaps = batch_gaps(batch_dir, df, cols)
    gaps_merged = merge_identical(gaps, cols)
    hcm, hcm_text = hcm_reference(batch_dir, df)
    cg, curves = (
        critical_gap_table(gaps_merged, cols, rng, hcm, n_boot_gaps, shown)
        if not gaps.empty
        else (pd.DataFrame(), [])
    )
    metrics.to_csv(out / "metrics.csv", index=False)
    rates.to_csv(out / "rates.csv", index=False)
    comparisons.to_csv(out / "comparisons.csv", index=False)
    cg.to_csv(out / "critical_gaps.csv", index=False)
    gaps.to_csv(out / "offered_gaps.csv", index=False)

    # ---- figures -------------------------------------------------------------------------
    ecdfs = [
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
            "Minimum post-encroachment time per run. Runs where no road user passed through a "
            "conflict zone the ego used have no PET and count as never, so the height of a curve "
            "at a threshold line is that group's conflict rate in the table above; PET 0 means "
            "the ego and a foe were in a conflict zone at the same time.",
        ),
        (
            "min_ttc",
            "minimum TTC [s]",
            {f"TTC {t.ttc:g} s": t.ttc},
            False,
            "Minimum time to collision after the go. Runs never on a collision course count as "
            "never; the height at the line is the low-TTC rate.",
        ),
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
    figures: list[tuple[Path, str]] = []
    for col, xl, lines, nan_never, caption in ecdfs:
        f = ecdf_figure(done, col, xl, out / f"fig_{col}.png", shown, lines, nan_never)
        if f is not None:
            figures.append((f, caption))
    acc_fig = acceptance_figure(curves, out / "fig_acceptance.png") if curves else None
    chosen = None
    if "min_pet" in done and len(done):
        pet = pd.to_numeric(done["min_pet"], errors="coerce")
        if np.isfinite(pet).any():
            chosen = str(done.loc[pet.idxmin(), "run_id"])
    traj = trajectory_figure(batch_dir, df, out / "fig_trajectories.png", shown, chosen)

    # ---- the summary table ---------------------------------------------------------------
    summary_rows, html_rows = [], []
    wait = metrics[metrics["metric"] == "wait_time"] if not metrics.empty else pd.DataFrame()
    for _, r in rates.iterrows():
        cgr = _cg_lookup(cg, r, cols)
        w = wait
        for c in cols:
            w = w[w[c].astype(str) == str(r[c])] if not w.empty else w
        wr = w.iloc[0] if len(w) else None
        rec = {c: r[c] for c in cols}
        rec |= {
            "runs": int(r["runs"]),
            "failed": int(r["failed"]),
            **{
                f"{e}_rate": r.get(f"{e}_rate", np.nan)
                for e in ("serious_conflict", "conflict", "collision")
            },
            "critical_gap_ml": cgr["ml_critical_gap"] if cgr is not None else np.nan,
            "critical_gap_raff": cgr["raff_critical_gap"] if cgr is not None else np.nan,
            "wait_mean": wr["mean"] if wr is not None else np.nan,
        }
        summary_rows.append(rec)
        if cgr is not None and np.isfinite(cgr["ml_critical_gap"]):
            cg_cell = critical_gap_cell(cgr, "ml", int(cgr["drivers_ml"]), t.min_n, n_boot_gaps)
        elif cgr is not None and np.isfinite(cgr["raff_critical_gap"]):
            note = html.escape(cgr["ml_note"])
            raff = cgr["raff_critical_gap"]
            cg_cell = f"&ndash;<br><small>ML: {note}; Raff {raff:.1f} s</small>"
        elif cgr is not None:
            cg_cell = f"&ndash;<br><small>{html.escape(cgr['ml_note'] or 'not estimable')}</small>"
        else:
            cg_cell = "&ndash;<br><small>no offered gaps</small>"
        wait_cell = (
            ci_cell(wr["mean"], wr["ci_low"], wr["ci_high"], int(wr["n"]), t.min_n)
            + (f"<br><small>{int(wr['n_missing'])} never went</small>" if wr["n_missing"] else "")
            if wr is not None
            else "&ndash;"
        )
        html_rows.append(
            [
                group_label_html(r, shown),
                f"{int(r['runs']) - int(r['failed'])}"
                + (f" <small>({int(r['failed'])} failed)</small>" if r["failed"] else ""),
                rate_cell(r, "serious_conflict", t.min_n),
                rate_cell(r, "conflict", t.min_n),
                rate_cell(r, "collision", t.min_n),
                cg_cell,
                wait_cell,
            ]
        )
    summary = pd.DataFrame(summary_rows)

    # ---- key comparisons -----------------------------------------------------------------
    key_measures = {
        "coupling": ["swing_width", "time_at_max_intensity", "event:serious_conflict"],
        "phenotype": ["wait_time", "event:serious_conflict", "event:unsafe_gap", "swing_width"],
    }

    key_html = "".join(
        comparison_table(c, key_measures.get(str(c["factor"].iloc[0])), cols, shown, t)
        for c in comps
    )

    # ---- tables of everything ------------------------------------------------------------
    grp_rows = (
        rates.apply(lambda r: group_label_html(r, shown), axis=1).tolist() if len(rates) else []
    )
    rate_rows = []
    for e in EVENTS:
        if f"{e}_rate" not in rates:
            continue
        rate_rows.append([label(e, t), *(rate_cell(r, e, t.min_n) for _, r in rates.iterrows())])
    counts_rows = []
    for name, col in (
        ("went onto an open road (no conflicting traffic judged)", "no_conflicting_traffic"),
        ("no road user through a conflict zone the ego used (no PET)", "no_conflict_zone_user"),
    ):
        if col in rates:
            counts_rows.append([name, *(str(int(v)) for v in rates[col])])

    present = [m for m in METRICS if not metrics.empty and m in set(metrics["metric"])]
    free = [m for m in present if m in coupling_free]
    dep = [m for m in present if m not in coupling_free]
    metric_html = []
    if free and "coupling" in cols:
        cols_free = [c for c in cols if c != "coupling"]
        mfree = metrics[metrics["coupling"] == sorted(metrics["coupling"].astype(str).unique())[0]]
        heads, rows = metric_rows(free, cols_free, mfree, shown, t)
        metric_html.append(
            "<h3>Measures equal under every coupling level in every seed</h3>"
            "<p class='note'>These do not depend on the coupling in this batch (the body feeds "
            "back into the decision only once the arm moves, after the go): shown once per "
            "phenotype.</p>" + html_table(["measure", *heads], rows)
        )
    if dep:
        heads, rows = metric_rows(dep, cols, metrics, shown, t)
        metric_html.append("<h3>Measures per group</h3>" + html_table(["measure", *heads], rows))

    cg_rows = []
    for _, r in cg.iterrows():
        cg_rows.append(
            [
                group_label_html(r, [c for c in cols if c in shown] or cols),
                f"{int(r['accepted'])} / {int(r['rejected'])}",
                f"{int(r['open_road'])}",
                f"{int(r['censored'])}",
                f"{int(r['drivers_ml'])}"
                + (
                    f" <small>({int(r['inconsistent'])} inconsistent)</small>"
                    if r["inconsistent"]
                    else ""
                ),
                critical_gap_cell(r, "ml", int(r["drivers_ml"]), t.min_n, n_boot_gaps)
                if np.isfinite(r["ml_critical_gap"])
                else f"&ndash;<br><small>{html.escape(r['ml_note'])}</small>",
                critical_gap_cell(r, "raff", int(r["runs"]), t.min_n, n_boot_gaps)
                if np.isfinite(r["raff_critical_gap"])
                else f"&ndash;<br><small>{html.escape(r['raff_note'])}</small>",
                fmt(r["hcm_critical_gap"], 1),
            ]
        )

    comp_html = []
    for c in comps:
        factor = str(c["factor"].iloc[0])
        same = factor_independent(c)
        names = [label(m.removeprefix("event:"), t) for m in c["measure"].unique() if m in same]
        note = (
            f"<p class='note'>Identical in every pair of every {factor} comparison (not "
            f"listed below): {html.escape('; '.join(names))}.</p>"
            if names
            else ""
        )
        comp_html.append(
            f"<h3>By {factor}, paired by seed (level minus reference, same seed)</h3>"
            + note
            + comparison_table(c[~c["measure"].isin(same)], None, cols, shown, t)
        )

    counts = df["status"].value_counts().to_dict()
    thr_rows = [
        [n, f"{v:g}" if v is not None else "per movement (HCM)", html.escape(m)]
        for n, v, m in t.rows()
    ]
    parts = [
        "<!DOCTYPE html><html lang='en'><head><meta charset='utf-8'>",
        "<meta name='viewport' content='width=device-width, initial-scale=1'>",
        f"<title>drivermodel report: {html.escape(batch_dir.name)}</title>",
        f"<style>{CSS}</style></head><body>",
        f"<h1>Safety report: batch {html.escape(batch_dir.name)}</h1>",
        f"<p>{len(df)} runs ("
        + ", ".join(f"{html.escape(str(k))}: {v}" for k, v in sorted(counts.items()))
        + f"), grouped by {html.escape(', '.join(shown) or 'nothing')}. Only finished runs (ok or "
        "collision) count in the rates and measures; failed runs are listed at the end.</p>",
        "<h2>Summary</h2>",
        "<p class='note'>Per group: event rates with Wilson 95% intervals and k/n runs; the "
        "critical gap by maximum likelihood (Troutbeck 1992) with a 95% bootstrap interval over "
        "the drivers; the mean wait at the stop line with a bootstrap interval. "
        f"No interval is given from fewer than {t.min_n} runs.</p>",
        html_table(
            [
                "group",
                "finished runs",
                label("serious_conflict", t),
                label("conflict", t),
                "collision",
                "critical gap (ML) [s]",
                "wait [s]",
            ],
            html_rows,
        ),
        "<h3>Key comparisons (paired by seed: the same seed is the same traffic)</h3>",
        "<p class='note'>Mean difference on the same seed (level minus reference), [95% "
        "bootstrap interval over the pairs], n pairs; one column per group it is within.</p>",
        key_html or "<p>No factor with two levels on common seeds.</p>",
        "<h2>Conflict measures and their rates</h2>",
        "<p class='note'>Each cell: rate, [Wilson 95% interval], events/finished runs. "
        "Thresholds and their sources are listed under Definitions.</p>",
        html_table(["event", *grp_rows], rate_rows + counts_rows),
        "<h2>Gap acceptance</h2>",
        f"<p class='note'>Every gap offered while the ego waited at the line, accepted or "
        f"rejected (definition below). Critical gap by maximum likelihood (Troutbeck 1992; "
        f"log-normal critical gaps, mean reported) and by Raff's method (Raff &amp; Hart 1950), "
        f"each with a 95% interval from {n_boot_gaps} resamples of the drivers. "
        f"{html.escape(hcm_text)}. Where the coupling levels offered and decided the same gaps "
        'in every seed they are merged ("weak = strong"), not counted twice.</p>',
        html_table(
            [
                "group",
                "accepted / rejected gaps",
                "open roads",
                "censored",
                "drivers (ML)",
                "critical gap, ML [s]",
                "critical gap, Raff [s]",
                "HCM base [s]",
            ],
            cg_rows,
        )
        if cg_rows
        else "<p>No offered gaps in this batch (no run folders with time series).</p>",
    ]
    if acc_fig is not None:
        parts.append(
            figure_html(
                acc_fig,
                "p(accept | gap): dots are the observed share of gaps accepted per 1 s "
                "bin (area ~ number of gaps), the line a logistic fit with its 95% band from "
                "resampling drivers; vertical lines mark the ML and Raff critical gaps and the "
                "HCM base value. Where the accepted and rejected gaps do not overlap no logistic "
                "curve exists and only the points are drawn.",
            )
        )
    parts += ["<h2>Comparisons</h2>", *comp_html] if comp_html else []
    parts.append("<h2>Distributions</h2>")
    parts += [figure_html(f, c) for f, c in figures]
    parts.append("<h2>Measures: mean [95% CI] n</h2>")
    parts += metric_html
    if traj is not None:
        parts.append(
            "<h2>Trajectories</h2>"
            + figure_html(
                traj,
                "Left: the junction (orange: the conflict zones of the turn; dashed: the "
                "reference path; arrow: its direction), every finished run's path after the go "
                "(dot: where it started moving), and in grey the foes of run "
                f"{html.escape(chosen or '-')} (the lowest PET; squares: where they were 2 s "
                "before the go). Right: the lateral offset from the reference path along it, "
                "where the groups' differences show.",
            )
        )
    from drivermodel.report.gaps import __doc__ as gap_doc

    parts += [
        "<h2>Definitions</h2>",
        "<h3>Thresholds</h3>",
        "<p class='note'>Defaults in drivermodel.metrics.thresholds; overridden by the batch "
        "file's [report.thresholds] and by drivermodel report --threshold NAME=VALUE.</p>",
        html_table(["name", "value", "meaning and source"], thr_rows, left=1),
        "<h3>Offered gaps</h3>",
        "<pre style='white-space:pre-wrap;font-size:13px'>" + html.escape(gap_doc or "") + "</pre>",
        "<p class='note'>Per-run measures: drivermodel.metrics (decision, conflict, manoeuvre). "
        "Paired differences: level minus reference on the same seed, bootstrap over pairs.</p>",
    ]
    failed = df[df["status"] == "failed"]
    if len(failed):
        parts += [
            "<h2>Failed runs</h2>",
            failed[[c for c in ("run_id", "message") if c in failed]].to_html(index=False),
        ]
    # each run (and the runs behind each conflict) linked to its viewer
    damaged = damaged_runs(batch_dir, df)
    if damaged:
        parts += [
            "<h2>Damaged run folders</h2>",
            f"<p class='note'>{len(damaged)} finished run(s) whose folder is missing or has an "
            "unreadable file: their rows of the summary table count in the rates and measures; "
            "what the report reads from their folders (offered gaps, trajectories, viewers) is "
            "incomplete. To redo them, delete their folders and run the batch again (a batch "
            "reruns the runs without a folder).</p>",
            html_table(
                ["run", "problem"],
                [[html.escape(k), html.escape(v)] for k, v in sorted(damaged.items())],
                left=2,
            ),
        ]
    problems = write_views(batch_dir, df, out) if views else {}
    parts += runs_section(df, out, cols, problems)
    parts.append("</body></html>")
    path = out / "report.html"
    path.write_text("\n".join(parts))
    return Report(path, summary, rates, t, damaged)


#: the files of a finished run folder the report reads (``drivermodel.sim.run``)
RUN_FILES = ("summary.json", "timeseries.parquet", "foes.parquet", "geometry.json")


def damaged_runs(batch_dir: Path, df: pd.DataFrame) -> dict[str, str]:
    """run_id -> the problem of each finished run whose folder is missing or has a file that
    cannot be read (parquet footers and JSON are read; the data are not)."""
    import json

    import pyarrow.parquet as pq

    out: dict[str, str] = {}
    finished = df[df["status"].isin(["ok", "collision"])]
    for _, row in finished.iterrows():
        rid = str(row["run_id"])
        rel = row.get("run_dir") if isinstance(row.get("run_dir"), str) else f"runs/{rid}"
        d = batch_dir / rel
        if not d.is_dir():
            out[rid] = f"no folder {rel}"
            continue
        for name in RUN_FILES:
            f = d / name
            try:
                if name.endswith(".parquet"):
                    pq.read_metadata(f)
                else:
                    json.loads(f.read_text(encoding="utf-8"))
            except Exception as err:  # whatever a damaged file raises
                why = "missing" if not f.exists() else type(err).__name__
                out[rid] = f"{rel}/{name}: {why}"
                break
    return out
