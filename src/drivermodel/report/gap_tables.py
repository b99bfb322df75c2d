"""Critical gaps per group of a batch: Troutbeck's ML and Raff's estimates with driver-
bootstrap CIs, the acceptance curve, and the HCM base critical gap of the movement."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pandas as pd

from drivermodel.errors import InputError
from drivermodel.io import read_toml
from drivermodel.report.batch_folder import finished_runs, run_folder
from drivermodel.report.critical_gap import (
    HCM_CRITICAL_GAP,
    acceptance_curve,
    bootstrap_ci,
    raff_critical_gap,
    troutbeck_mle,
)
from drivermodel.report.gaps import driver_gaps

#: the minor (stop-controlled) approaches of the two-way stop network (sumo_net/README.md)
_TWOWAY_MINOR = {"N2C", "S2C"}


def hcm_reference(batch_dir: Path, summary: pd.DataFrame) -> tuple[float, str]:
    """The HCM base critical gap [s] of the batch's ego movement, and what it is; nan with the
    reason where HCM's TWSC critical headways do not apply (an all-way stop has none)."""
    done = finished_runs(summary)
    for _, row in done.iterrows():
        try:
            run = run_folder(batch_dir, row["run_id"], row.get("run_dir"))
            sc = read_toml(run / "scenario.toml", "resolved scenario")
            variant = sc.get("network", {}).get("variant")
            approach = sc.get("ego", {}).get("approach")
            turn = sc.get("ego", {}).get("turn")
        except (InputError, AttributeError):  # unreadable, or not tables as a run writes them
            continue
        if variant == "twoway_stop" and turn == "left":
            if approach in _TWOWAY_MINOR:
                v = HCM_CRITICAL_GAP["minor_left"]
                return v, f"HCM base critical headway, minor-street left turn at a TWSC: {v} s"
            v = HCM_CRITICAL_GAP["major_left"]
            return v, f"HCM base critical headway, major-street left turn at a TWSC: {v} s"
        if variant == "allway_stop":
            return math.nan, (
                "HCM gives no critical gap at an all-way stop (its AWSC method uses departure "
                "headways: 3.2 s base, +0.2 s for a left turn)"
            )
        return math.nan, f"no HCM critical gap for a {turn} turn on network {variant!r}"
    return math.nan, "no finished run to read the movement from"


def _fingerprint(g: pd.DataFrame) -> tuple:
    return tuple(
        sorted(zip(g["seed"], g["outcome"], np.round(g["size"].to_numpy(float), 6), strict=True))
    )


def merge_identical(gaps: pd.DataFrame, cols: list[str], factor: str = "coupling") -> pd.DataFrame:
    """Gaps per group, with the levels of ``factor`` merged where every level offered and
    decided the same gaps on every seed (the same drivers seen twice: pooling them would count
    each driver twice). The merged group's ``factor`` value reads "weak = strong"."""
    if factor not in cols or gaps.empty:
        return gaps
    others = [c for c in cols if c != factor]
    parts = []
    groups = gaps.groupby(others, dropna=False, sort=True) if others else [((), gaps)]
    for _, g in groups:
        levels = sorted(g[factor].astype(str).unique())
        prints = {lv: _fingerprint(g[g[factor].astype(str) == lv]) for lv in levels}
        if len(levels) > 1 and len(set(prints.values())) == 1:
            keep = g[g[factor].astype(str) == levels[0]].copy()
            keep[factor] = " = ".join(levels)
            parts.append(keep)
        else:
            parts.append(g)
    return pd.concat(parts, ignore_index=True)


def critical_gap_table(
    gaps: pd.DataFrame,
    cols: list[str],
    rng: np.random.Generator,
    hcm: float = math.nan,
    n_boot: int = 500,
    label_cols: list[str] | None = None,
) -> tuple[pd.DataFrame, list[dict]]:
    """One row per group: offered, accepted, rejected gaps, drivers, open roads, inconsistent
    drivers, the ML critical gap (Troutbeck 1992) and Raff's, each with a 95 % CI from
    resampling the runs, and the HCM base value; plus the acceptance curves for the figure."""
    rows, curves = [], []
    grid = np.linspace(
        0.0, max(12.0, float(np.nanmax(np.r_[gaps["size"].replace(np.inf, np.nan), 0]))), 121
    )
    groups = gaps.groupby(cols, dropna=False, sort=True) if cols else [((), gaps)]
    for key, g in groups:
        key = key if isinstance(key, tuple) else (key,)
        finite = g[np.isfinite(g["size"].to_numpy(float))]
        d = driver_gaps(g)
        a, r = d["accepted"].to_numpy(float), d["max_rejected"].to_numpy(float)
        mle = troutbeck_mle(a, r)
        runs = sorted(finite["run_id"].unique())
        acc = {
            k: v.loc[v["outcome"] == "accepted", "size"].to_numpy(float)
            for k, v in finite.groupby("run_id")
        }
        rej = {
            k: v.loc[v["outcome"] == "rejected", "size"].to_numpy(float)
            for k, v in finite.groupby("run_id")
        }
        raff = raff_critical_gap(
            np.concatenate([acc[k] for k in runs]) if runs else [],
            np.concatenate([rej[k] for k in runs]) if runs else [],
        )
        mle_ci = (math.nan, math.nan, 0)
        if np.isfinite(mle["critical_gap"]):
            start = (mle["mu"], mle["sigma"])
            mle_ci = bootstrap_ci(
                len(a),
                lambda idx, a=a, r=r, start=start: troutbeck_mle(a[idx], r[idx], start)[
                    "critical_gap"
                ],
                rng,
                n_boot,
            )
        raff_ci = (math.nan, math.nan, 0)
        if np.isfinite(raff["critical_gap"]):
            raff_ci = bootstrap_ci(
                len(runs),
                lambda idx, acc=acc, rej=rej, runs=runs: raff_critical_gap(
                    np.concatenate([acc[runs[j]] for j in idx]),
                    np.concatenate([rej[runs[j]] for j in idx]),
                )["critical_gap"],
                rng,
                n_boot,
            )
        row = {
            **dict(zip(cols, key, strict=True)),
            "runs": int(g["run_id"].nunique()),
            "offered": int(g["outcome"].isin(["accepted", "rejected"]).sum()),
            "accepted": int((finite["outcome"] == "accepted").sum()),
            "rejected": int((finite["outcome"] == "rejected").sum()),
            "censored": int((g["outcome"] == "censored").sum()),
            "open_road": int((~np.isfinite(g["size"].to_numpy(float))).sum()),
            "drivers_ml": int(mle["n_drivers"]),
            "inconsistent": int(mle["n_inconsistent"]),
            "ml_critical_gap": mle["critical_gap"],
            "ml_ci_low": mle_ci[0],
            "ml_ci_high": mle_ci[1],
            "ml_boot_ok": mle_ci[2],
            "ml_sigma_log": mle["sigma"],
            "ml_note": mle["reason"],
            # the spread at its search's lower bound (every rejected gap below every accepted
            # one): the data fix an interval, the estimate is its most likely point
            "ml_at_bound": bool(mle["at_bound"]),
            "raff_critical_gap": raff["critical_gap"],
            "raff_ci_low": raff_ci[0],
            "raff_ci_high": raff_ci[1],
            "raff_boot_ok": raff_ci[2],
            "raff_note": raff["reason"],
            "hcm_critical_gap": hcm,
        }
        rows.append(row)
        shown = label_cols if label_cols is not None else cols
        label = " / ".join(str(v) for c, v in zip(cols, key, strict=True) if c in shown) or "all"
        curves.append(
            {
                "label": label,
                "grid": grid,
                "curve": acceptance_curve(g, rng, grid, n_boot),
                "mle": mle["critical_gap"],
                "raff": raff["critical_gap"],
                "hcm": hcm,
            }
        )
    return pd.DataFrame(rows), curves
