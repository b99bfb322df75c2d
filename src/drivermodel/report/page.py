"""The report's page: the summary table of the groups and the one self-contained HTML file made
of the tables and figures that :mod:`drivermodel.report.build` computed."""

from __future__ import annotations

import html
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd

from drivermodel.metrics.control import REASONS
from drivermodel.metrics.outcome import reason_words, shown_status
from drivermodel.metrics.thresholds import SafetyThresholds
from drivermodel.report.batch_folder import finished_runs, lost_control
from drivermodel.report.compare import factor_independent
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
from drivermodel.report.tables import EVENTS, METRICS, label

#: the criteria of a lost run, in words (drivermodel.metrics.control)
LOST_WORDS = {r: reason_words(r) for r in REASONS}
LOST_DEFINITION = "; ".join(LOST_WORDS.values())

#: the measures of the key comparisons, per factor
KEY_MEASURES = {
    "coupling": ["swing_width", "time_at_max_intensity", "event:serious_conflict"],
    "phenotype": ["wait_time", "event:serious_conflict", "event:unsafe_gap", "swing_width"],
}


@dataclass(frozen=True)
class PageContent:
    """What the page shows: the batch's tables (as written to the CSV files) and figures."""

    batch_dir: Path
    df: pd.DataFrame  # the summary table of the batch, one row per run
    cols: list[str]  # the group columns
    shown: list[str]  # the group columns that vary (the groups' labels)
    t: SafetyThresholds
    n_boot_gaps: int  # resamples of the drivers behind each critical-gap interval
    metrics: pd.DataFrame  # metrics.csv
    rates: pd.DataFrame  # rates.csv
    comps: list[pd.DataFrame]  # the paired comparisons, one table per factor
    coupling_free: set[str]  # the measures equal under every coupling level in every seed
    cg: pd.DataFrame  # critical_gaps.csv
    hcm_text: str  # what HCM's base critical gap of the batch is
    summary_rows: list[list[str]]  # the summary table's cells (:func:`summary_table`)
    figures: list[tuple[Path, str]]  # the ECDFs and their captions
    acc_fig: Path | None  # p(accept | gap)
    traj: Path | None  # the trajectories
    chosen: str | None  # the run whose foes the trajectories show
    damaged: dict[str, str]  # run_id -> what is wrong with its folder
    runs_html: list[str]  # the runs (and the runs behind each conflict) with their viewers


#: under a maximum-likelihood critical gap whose spread sits at its search's lower bound
AT_BOUND_NOTE = (
    "<br><small>spread at its lower bound: every rejected gap is shorter than every accepted "
    "one, so the data fix an interval and this is its most likely point</small>"
)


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


def summary_table(
    rates: pd.DataFrame,
    cg: pd.DataFrame,
    metrics: pd.DataFrame,
    cols: list[str],
    shown: list[str],
    t: SafetyThresholds,
    n_boot_gaps: int,
) -> tuple[pd.DataFrame, list[list[str]]]:
    """Per group (the rows of ``rates``): runs, rates, critical gap and mean wait, as numbers
    (the :class:`~drivermodel.report.build.Report`'s summary) and as the page's cells."""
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
            "control_lost": int(r.get("control_lost", 0)),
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
            cg_cell += AT_BOUND_NOTE if cgr.get("ml_at_bound", False) else ""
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
                lost_cell(r),
                rate_cell(r, "serious_conflict", t.min_n),
                rate_cell(r, "conflict", t.min_n),
                rate_cell(r, "collision", t.min_n),
                cg_cell,
                wait_cell,
            ]
        )
    return pd.DataFrame(summary_rows), html_rows


def lost_cell(r: pd.Series) -> str:
    """A group's runs that lost the car, with the first criterion of each (counted apart)."""
    k = int(r.get("control_lost", 0) or 0)
    if not k:
        return "0"
    parts = [
        f"{int(r.get(f'control_lost_{reason}', 0) or 0)} {html.escape(word)}"
        for reason, word in LOST_WORDS.items()
        if r.get(f"control_lost_{reason}", 0)
    ]
    return f"<b>{k}</b>" + (f"<br><small>{', '.join(parts)}</small>" if parts else "")


def _rate_rows(c: PageContent) -> list[list[str]]:
    """The rows of the table of conflict measures: one per event, then the runs without one."""
    t, rates = c.t, c.rates
    rate_rows = []
    for e in EVENTS:
        if f"{e}_rate" not in rates:
            continue
        rate_rows.append([label(e, t), *(rate_cell(r, e, t.min_n) for _, r in rates.iterrows())])
    counts_rows = []
    if "control_lost" in rates:
        counts_rows.append(
            [
                "lost control (counted apart: not in the rates above)",
                *(lost_cell(r) for _, r in rates.iterrows()),
            ]
        )
    for name, col in (
        ("went onto an open road (no conflicting traffic judged)", "no_conflicting_traffic"),
        (
            "no road user whose path crossed or merged with the ego's (no PET)",
            "no_conflict_zone_user",
        ),
    ):
        if col in rates:
            counts_rows.append([name, *(str(int(v)) for v in rates[col])])
    return rate_rows + counts_rows


def _metric_html(c: PageContent) -> list[str]:
    """The measures' tables: those equal under every coupling level once per phenotype, then
    the rest per group."""
    metrics, cols, shown, t = c.metrics, c.cols, c.shown, c.t
    present = [m for m in METRICS if not metrics.empty and m in set(metrics["metric"])]
    free = [m for m in present if m in c.coupling_free]
    dep = [m for m in present if m not in c.coupling_free]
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
    return metric_html


def _critical_gap_rows(c: PageContent) -> list[list[str]]:
    """The rows of the gap-acceptance table, one per group of ``critical_gaps.csv``."""
    cols, t, n_boot_gaps = c.cols, c.t, c.n_boot_gaps
    cg_rows = []
    for _, r in c.cg.iterrows():
        cg_rows.append(
            [
                group_label_html(r, [col for col in cols if col in c.shown] or cols),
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
                + (AT_BOUND_NOTE if r.get("ml_at_bound", False) else "")
                if np.isfinite(r["ml_critical_gap"])
                else f"&ndash;<br><small>{html.escape(r['ml_note'])}</small>",
                critical_gap_cell(r, "raff", int(r["runs"]), t.min_n, n_boot_gaps)
                if np.isfinite(r["raff_critical_gap"])
                else f"&ndash;<br><small>{html.escape(r['raff_note'])}</small>",
                fmt(r["hcm_critical_gap"], 1),
            ]
        )
    return cg_rows


def _comparison_html(c: PageContent) -> list[str]:
    """Per factor, the paired comparisons (the measures identical in every pair named once)."""
    comp_html = []
    for comp in c.comps:
        factor = str(comp["factor"].iloc[0])
        same = factor_independent(comp)
        names = [
            label(m.removeprefix("event:"), c.t) for m in comp["measure"].unique() if m in same
        ]
        note = (
            f"<p class='note'>Identical in every pair of every {factor} comparison (not "
            f"listed below): {html.escape('; '.join(names))}.</p>"
            if names
            else ""
        )
        comp_html.append(
            f"<h3>By {factor}, paired by seed (level minus reference, same seed)</h3>"
            + note
            + comparison_table(comp[~comp["measure"].isin(same)], None, c.cols, c.shown, c.t)
        )
    return comp_html


def _top(c: PageContent) -> list[str]:
    """The head of the page, the summary table and the key comparisons."""
    df, t, shown = c.df, c.t, c.shown
    # the runs by their status as every consumer shows it (metrics.outcome.shown_status)
    counts = pd.Series([shown_status(r) for r in df.to_dict("records")]).value_counts().to_dict()
    n_lost = int(lost_control(finished_runs(df)).sum())
    key_html = "".join(
        comparison_table(comp, KEY_MEASURES.get(str(comp["factor"].iloc[0])), c.cols, shown, t)
        for comp in c.comps
    )
    return [
        "<!DOCTYPE html><html lang='en'><head><meta charset='utf-8'>",
        "<meta name='viewport' content='width=device-width, initial-scale=1'>",
        f"<title>drivermodel report: {html.escape(c.batch_dir.name)}</title>",
        f"<style>{CSS}</style></head><body>",
        f"<h1>Safety report: batch {html.escape(c.batch_dir.name)}</h1>",
        f"<p>{len(df)} runs ("
        + ", ".join(f"{html.escape(str(k))}: {v}" for k, v in sorted(counts.items()))
        + f"), grouped by {html.escape(', '.join(shown) or 'nothing')}. Only finished runs (ok or "
        "collision) that kept the car count in the rates, measures, comparisons and "
        f"distributions; failed runs are listed at the end. {n_lost} finished run(s) lost "
        f"control ({html.escape(LOST_DEFINITION)}): they are counted apart (the lost-control "
        "column) and left out of the collision and conflict rates, because what followed the "
        "loss is the model's failure to drive, not the phenotype's risk.</p>",
        "<h2>Summary</h2>",
        "<p class='note'>Per group: event rates with Wilson 95% intervals and k/n runs; the "
        "critical gap by maximum likelihood (Troutbeck 1992) with a 95% bootstrap interval over "
        "the drivers; the mean wait at the stop line with a bootstrap interval. "
        f"No interval is given from fewer than {t.min_n} runs.</p>",
        html_table(
            [
                "group",
                "finished runs",
                "lost control (not in the rates)",
                label("serious_conflict", t),
                label("conflict", t),
                "collision",
                "critical gap (ML) [s]",
                "wait [s]",
            ],
            c.summary_rows,
        ),
        "<h3>Key comparisons (paired by seed: the same seed is the same traffic)</h3>",
        "<p class='note'>Mean difference on the same seed (level minus reference), [95% "
        "bootstrap interval over the pairs], n pairs; one column per group it is within.</p>",
        key_html or "<p>No factor with two levels on common seeds.</p>",
    ]


def _rates_and_gaps(c: PageContent) -> list[str]:
    """The table of conflict measures and the gap-acceptance section."""
    grp_rows = (
        c.rates.apply(lambda r: group_label_html(r, c.shown), axis=1).tolist()
        if len(c.rates)
        else []
    )
    cg_rows = _critical_gap_rows(c)
    parts = [
        "<h2>Conflict measures and their rates</h2>",
        "<p class='note'>Each cell: rate, [Wilson 95% interval], events/finished runs that kept "
        "the car. Thresholds and their sources are listed under Definitions.</p>",
        html_table(["event", *grp_rows], _rate_rows(c)),
        "<h2>Gap acceptance</h2>",
        f"<p class='note'>Every gap offered while the ego waited at the line, accepted or "
        f"rejected (definition below). Critical gap by maximum likelihood (Troutbeck 1992; "
        f"log-normal critical gaps, mean reported) and by Raff's method (Raff &amp; Hart 1950), "
        f"each with a 95% interval from {c.n_boot_gaps} resamples of the drivers. "
        f"{html.escape(c.hcm_text)}. Where the coupling levels offered and decided the same gaps "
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
    if c.acc_fig is not None:
        parts.append(
            figure_html(
                c.acc_fig,
                "p(accept | gap): dots are the observed share of gaps accepted per 1 s "
                "bin (area ~ number of gaps), the line a logistic fit with its 95% band from "
                "resampling drivers; vertical lines mark the ML and Raff critical gaps and the "
                "HCM base value. Where the accepted and rejected gaps do not overlap no logistic "
                "curve exists and only the points are drawn.",
            )
        )
    return parts


def _distributions(c: PageContent) -> list[str]:
    """The paired comparisons, the ECDFs, the measures and the trajectories."""
    comp_html = _comparison_html(c)
    parts = ["<h2>Comparisons</h2>", *comp_html] if comp_html else []
    parts.append("<h2>Distributions</h2>")
    parts += [figure_html(f, caption) for f, caption in c.figures]
    parts.append("<h2>Measures: mean [95% CI] n</h2>")
    parts += _metric_html(c)
    if c.traj is not None:
        parts.append(
            "<h2>Trajectories</h2>"
            + figure_html(
                c.traj,
                "Left: the junction (orange: the conflict zones of the turn; dashed: the "
                "reference path; arrow: its direction), every finished run's path after the go "
                "(dot: where it started moving), and in grey the foes of run "
                f"{html.escape(c.chosen or '-')} (the lowest PET; squares: where they were 2 s "
                "before the go). Right: the lateral offset from the reference path along it, "
                "where the groups' differences show.",
            )
        )
    return parts


def _definitions_and_problems(c: PageContent) -> list[str]:
    """The thresholds and the definition of an offered gap, then the failed runs and the
    damaged run folders."""
    from drivermodel.report.gaps import __doc__ as gap_doc

    thr_rows = [
        [n, f"{v:g}" if v is not None else "per movement (HCM)", html.escape(m)]
        for n, v, m in c.t.rows()
    ]
    parts = [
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
    failed = c.df[c.df["status"] == "failed"]
    if len(failed):
        parts += [
            "<h2>Failed runs</h2>",
            failed[[col for col in ("run_id", "message") if col in failed]].to_html(index=False),
        ]
    if c.damaged:
        parts += [
            "<h2>Damaged run folders</h2>",
            f"<p class='note'>{len(c.damaged)} finished run(s) whose folder is missing or has an "
            "unreadable file: their rows of the summary table count in the rates and measures; "
            "what the report reads from their folders (offered gaps, trajectories, viewers) is "
            "incomplete. To redo them, delete their folders and run the batch again (a batch "
            "reruns the runs without a folder).</p>",
            html_table(
                ["run", "problem"],
                [[html.escape(k), html.escape(v)] for k, v in sorted(c.damaged.items())],
                left=2,
            ),
        ]
    return parts


def render_page(c: PageContent) -> str:
    """The report's HTML: the summary, the rates and gaps, the distributions, the definitions,
    and each run with a link to its viewer."""
    parts = [*_top(c), *_rates_and_gaps(c), *_distributions(c), *_definitions_and_problems(c)]
    parts += c.runs_html
    parts.append("</body></html>")
    return "\n".join(parts)
