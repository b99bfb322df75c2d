"""Comparisons that use the batch's design: the same seed gives the same traffic, so two
levels of one factor (strong vs weak coupling; a phenotype vs the reference phenotype) are
compared run by run on the same seed, all other group columns equal. The paired differences
get a bootstrap CI of their mean over the pairs (:func:`drivermodel.report.stats.
paired_difference`) and their number of pairs; a measure equal in every pair is flagged
(``all_equal``: it does not depend on that factor in this batch).
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from drivermodel.metrics.thresholds import SafetyThresholds
from drivermodel.report.batch_folder import risk_runs
from drivermodel.report.stats import paired_difference
from drivermodel.report.tables import METRICS, run_events

#: the reference phenotype of the phenotype comparisons, when the batch has it
REFERENCE_PHENOTYPE = "neutral"


def _levels(values: list[str], factor: str) -> tuple[str, list[str]]:
    """(reference level, the others) of a factor."""
    values = sorted(values)
    if factor == "coupling" and {"weak", "strong"} <= set(values):
        return "weak", [v for v in values if v != "weak"]
    if factor == "phenotype" and REFERENCE_PHENOTYPE in values:
        return REFERENCE_PHENOTYPE, [v for v in values if v != REFERENCE_PHENOTYPE]
    return values[0], values[1:]


def measures_frame(df: pd.DataFrame, thresholds: SafetyThresholds | None = None) -> pd.DataFrame:
    """Per run, every numeric measure of ``METRICS`` present and every event as 0/1 (a paired
    difference of events is a difference of rates)."""
    m = pd.DataFrame(index=df.index)
    for name in METRICS:
        if name in df.columns:
            m[name] = pd.to_numeric(df[name], errors="coerce").astype(float)
    ev = run_events(df, thresholds).astype(float)
    return pd.concat([m, ev.add_prefix("event:")], axis=1)


def paired_comparisons(
    df: pd.DataFrame,
    factor: str,
    cols: list[str],
    rng: np.random.Generator,
    thresholds: SafetyThresholds | None = None,
    n_boot: int = 2000,
) -> pd.DataFrame:
    """Paired-by-seed differences (level - reference) of every measure between the levels of
    ``factor`` (a column of ``cols``), within each combination of the other group columns.

    One row per (other group columns, level, measure): ``comparison`` ("strong - weak"),
    ``n_pairs``, ``mean``, ``ci_low``, ``ci_high`` (nan from fewer than ``min_n`` pairs) and
    ``all_equal``. Only finished runs that kept the car count (``risk_runs``); a pair needs
    both runs counted with a finite value.
    """
    t = thresholds or SafetyThresholds()
    done = risk_runs(df)  # finished, and kept the car
    if factor not in cols or "seed" not in done.columns or done[factor].nunique() < 2:
        return pd.DataFrame()
    others = [c for c in cols if c != factor]
    values = measures_frame(done, t)
    data = pd.concat([done[[*cols, "seed"]], values], axis=1)
    rows = []
    groups = data.groupby(others, dropna=False, sort=True) if others else [((), data)]
    for key, g in groups:
        key = key if isinstance(key, tuple) else (key,)
        ref, levels = _levels([str(v) for v in g[factor].dropna().unique()], factor)
        base = g[g[factor].astype(str) == ref].drop_duplicates("seed").set_index("seed")
        for level in levels:
            other = g[g[factor].astype(str) == level].drop_duplicates("seed").set_index("seed")
            seeds = base.index.intersection(other.index)
            for measure in values.columns:
                d = paired_difference(
                    other.loc[seeds, measure].to_numpy(float),
                    base.loc[seeds, measure].to_numpy(float),
                    rng,
                    n_boot,
                )
                if d["n"] < t.min_n:
                    d["ci_low"] = d["ci_high"] = np.nan
                rows.append(
                    {
                        **dict(zip(others, key, strict=True)),
                        "factor": factor,
                        "comparison": f"{level} - {ref}",
                        "measure": measure,
                        "n_pairs": d["n"],
                        "mean": d["mean"],
                        "ci_low": d["ci_low"],
                        "ci_high": d["ci_high"],
                        "all_equal": bool(d["all_equal"]),
                    }
                )
    return pd.DataFrame(rows)


def factor_independent(comparisons: pd.DataFrame) -> set[str]:
    """Measures equal in every pair of every comparison of a factor (with at least one pair):
    they do not depend on that factor in this batch, so the report shows them once."""
    if comparisons.empty:
        return set()
    c = comparisons[comparisons["n_pairs"] > 0]
    agg = c.groupby("measure")["all_equal"].all()
    return set(agg[agg].index)
