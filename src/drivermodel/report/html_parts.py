"""HTML pieces of the report: cells with their intervals (or why there is none), tables,
embedded figures, and the comparison and metrics tables."""

from __future__ import annotations

import base64
import html
import math
from pathlib import Path

import numpy as np
import pandas as pd

from drivermodel.metrics.thresholds import SafetyThresholds
from drivermodel.report.tables import MEDIAN_METRICS, label

CSS = """
body{font-family:system-ui,sans-serif;font-size:15px;line-height:1.45;max-width:1220px;
margin:1.5em auto;padding:0 12px;color:#222}
h1{font-size:1.6em}h2{margin-top:1.8em;border-bottom:1px solid #ddd}
table{border-collapse:collapse;margin:0.6em 0 1em;font-size:13.5px}
th,td{border:1px solid #ccc;padding:4px 7px;vertical-align:top}
th{background:#f3f3f3;text-align:left;font-weight:600}td{text-align:right}
td.l{text-align:left}small{color:#666}.few{color:#a33}
figure{margin:1em 0}figure img{max-width:100%;height:auto;border:1px solid #eee}
figcaption{font-size:14px;color:#333;max-width:70em}p.note{font-size:14px;color:#444;max-width:75em}
"""


def fmt(v: float, digits: int = 2) -> str:
    return (
        "&ndash;"
        if v is None or (isinstance(v, float) and not math.isfinite(v))
        else f"{v:.{digits}f}"
    )


def ci_cell(mean: float, lo: float, hi: float, n: int, min_n: int, digits: int = 2) -> str:
    if mean is None or not np.isfinite(mean):
        return f"&ndash; <small>n={n}</small>"
    if n < min_n or not np.isfinite(lo):
        return f"{fmt(mean, digits)}<br><small class='few'>n={n}: too few runs</small>"
    return f"{fmt(mean, digits)}<br><small>[{fmt(lo, digits)}, {fmt(hi, digits)}] n={n}</small>"


def critical_gap_cell(row: pd.Series, est: str, n: int, min_n: int, n_boot: int) -> str:
    """A critical gap with its bootstrap CI, or why it has none."""
    v, lo, hi = row[f"{est}_critical_gap"], row[f"{est}_ci_low"], row[f"{est}_ci_high"]
    if n < min_n:
        return f"{v:.2f}<br><small class='few'>n={n}: too few runs</small>"
    if not np.isfinite(lo):
        ok = int(row.get(f"{est}_boot_ok", 0))
        return (
            f"{v:.2f}<br><small class='few'>no interval: estimable in only {ok} of {n_boot} "
            f"resamples of the {n} drivers</small>"
        )
    return f"{v:.2f}<br><small>[{lo:.2f}, {hi:.2f}] n={n}</small>"


def rate_cell(row: pd.Series, e: str, min_n: int) -> str:
    if f"{e}_rate" not in row or pd.isna(row.get(f"{e}_n")):
        return "&ndash;"
    k, n = int(row[f"{e}_k"]), int(row[f"{e}_n"])
    if n < min_n:
        return f"{k}/{n}<br><small class='few'>too few runs</small>"
    return (
        f"{row[f'{e}_rate']:.2f}<br><small>[{row[f'{e}_ci_low']:.2f}, "
        f"{row[f'{e}_ci_high']:.2f}] {k}/{n}</small>"
    )


def html_table(header: list[str], rows: list[list[str]], left: int = 1) -> str:
    th = "".join(f"<th>{h}</th>" for h in header)
    body = []
    for r in rows:
        cells = [
            f"<td class='l'>{c}</td>" if i < left else f"<td>{c}</td>" for i, c in enumerate(r)
        ]
        body.append("<tr>" + "".join(cells) + "</tr>")
    return f"<table><thead><tr>{th}</tr></thead><tbody>{''.join(body)}</tbody></table>"


def figure_html(path: Path, caption: str) -> str:
    data = base64.b64encode(path.read_bytes()).decode("ascii")
    return (
        f'<figure><img src="data:image/png;base64,{data}" alt="{html.escape(path.stem)}">'
        f"<figcaption>{caption}</figcaption></figure>"
    )


def group_label_html(row: pd.Series | dict, cols: list[str]) -> str:
    return " / ".join(html.escape(str(row[c])) for c in cols) or "all"


def comparison_table(
    c: pd.DataFrame,
    measures: list[str] | None,
    cols: list[str],
    shown: list[str],
    t: SafetyThresholds,
) -> str:
    """Paired differences as a table: one row per measure, one column per comparison
    and combination of the other group columns (e.g. strong - weak, per phenotype)."""
    if measures is not None:
        c = c[c["measure"].isin(measures)]
    if c.empty:
        return ""
    within = c.apply(
        lambda r: (
            ", ".join(
                html.escape(str(r[k]))
                for k in cols
                if k in r and k != r["factor"] and pd.notna(r.get(k)) and k in shown
            )
            or "all"
        ),
        axis=1,
    )
    heads = list(dict.fromkeys(zip(c["comparison"], within, strict=True)))
    names = list(dict.fromkeys(c["measure"]))
    if measures is not None:
        names.sort(key=measures.index)
    cells: dict[tuple, str] = {}
    for (_, r), w in zip(c.iterrows(), within, strict=True):
        if r["n_pairs"] == 0:
            cell = "&ndash;<br><small>no pairs with a value</small>"
        elif r["all_equal"]:
            cell = f"0<br><small>identical in all {int(r['n_pairs'])} pairs</small>"
        else:
            cell = ci_cell(r["mean"], r["ci_low"], r["ci_high"], int(r["n_pairs"]), t.min_n, 3)
        cells[(r["measure"], r["comparison"], w)] = cell
    rows = []
    for m in names:
        name = label(m.removeprefix("event:"), t)
        name += " (rate)" if m.startswith("event:") else ""
        rows.append([name, *(cells.get((m, comp, w), "&ndash;") for comp, w in heads)])
    header = [f"{html.escape(comp)}<br><small>{w}</small>" for comp, w in heads]
    return html_table(["measure", *header], rows, left=1)


def metric_rows(
    names: list[str], cols_: list[str], mtab: pd.DataFrame, shown: list[str], t: SafetyThresholds
) -> tuple[list[str], list[list[str]]]:
    """Header (one group per column) and rows (one measure each) of a metrics table."""
    keys = mtab[cols_].drop_duplicates() if cols_ else pd.DataFrame([{}])
    heads = [
        group_label_html(k, [c for c in cols_ if c in shown] or cols_) for _, k in keys.iterrows()
    ]
    rows = []
    for mname in names:
        cells = [label(mname, t)]
        for _, k in keys.iterrows():
            sel = mtab[mtab["metric"] == mname]
            for c in cols_:
                sel = sel[sel[c].astype(str) == str(k[c])]
            if sel.empty:
                cells.append("&ndash;")
                continue
            s = sel.iloc[0]
            extra = []
            if s["n_inf"]:
                extra.append(f"{int(s['n_inf'])} never")
            if s["n_missing"]:
                extra.append(f"{int(s['n_missing'])} no value")
            if mname in MEDIAN_METRICS and "median" in s:
                # a per-run extreme: its median over the runs that had one, not a mean
                value = s["median"]
                cell = (
                    f"{fmt(value, 2)}<br><small>median, n={int(s['n'])}</small>"
                    if np.isfinite(value)
                    else f"&ndash; <small>n={int(s['n'])}</small>"
                )
            else:
                cell = ci_cell(s["mean"], s["ci_low"], s["ci_high"], int(s["n"]), t.min_n)
            cells.append(cell + (f"<br><small>{', '.join(extra)}</small>" if extra else ""))
        rows.append(cells)
    return heads, rows
