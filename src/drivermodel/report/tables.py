"""The report's tables: metrics per group with bootstrap CIs, and the event rates."""

from __future__ import annotations

import numpy as np
import pandas as pd

from drivermodel.metrics.control import REASONS, control_lost_reason
from drivermodel.metrics.outcome import collided
from drivermodel.metrics.thresholds import SafetyThresholds
from drivermodel.report.batch_folder import finished_runs, lost_control, risk_runs
from drivermodel.report.stats import bootstrap_mean_ci, wilson_ci

#: the metrics of the table, in order, with their units
METRICS: dict[str, str] = {
    "decision_time": "s",
    "wait_time": "s",
    "rejected_gaps": "-",
    "accepted_gap_tta": "s",
    "accepted_gap_distance": "m",
    "min_pet": "s",
    "min_ttc": "s",
    "max_drac": "m/s^2",
    "min_ttc_path": "s",
    "max_drac_path": "m/s^2",
    "foe_hard_brakes": "-",
    "swing_width": "m",
    "opposing_encroachment": "m",
    "offroad_distance": "m",
    "turn_duration": "s",
    "peak_lat_acc": "m/s^2",
    "peak_lat_jerk": "m/s^3",
    "peak_wheel_rate": "rad/s",
    "muscle_effort": "s",
    "peak_activation": "-",
    "time_saturated": "s",
    "time_at_max_intensity": "s",
}

GROUPS = ("phenotype", "coupling", "scenario", "network")

#: per-run extremes (a run's minimum or maximum) whose table cell is the median over runs,
#: not the mean: one run near a collision (DRAC growing without bound as TTC -> 0) would
#: carry a mean of maxima
MEDIAN_METRICS = frozenset({"min_pet", "min_ttc", "max_drac", "min_ttc_path", "max_drac_path"})

#: labels in words, with units, of the measures and events the report shows
LABELS: dict[str, str] = {
    "decision_time": "decision time [s]",
    "wait_time": "wait at the stop line [s]",
    "rejected_gaps": "gaps rejected [-]",
    "accepted_gap_tta": "accepted gap, TTA at the go [s]",
    "accepted_gap_distance": "accepted gap, distance at the go [m]",
    "min_pet": "minimum PET [s]",
    "min_ttc": "minimum TTC [s]",
    "max_drac": "maximum DRAC imposed on a foe [m/s\u00b2]",
    "min_ttc_path": "minimum TTC along the paths [s]",
    "max_drac_path": "maximum DRAC along the paths [m/s\u00b2]",
    "foe_hard_brakes": "foes' hard-braking episodes [-]",
    "swing_width": "swing width [m]",
    "opposing_encroachment": "encroachment on the opposing lane [m]",
    "offroad_distance": "distance off the road [m]",
    "turn_duration": "turn duration [s]",
    "peak_lat_acc": "peak lateral acceleration [m/s\u00b2]",
    "peak_lat_jerk": "peak lateral jerk [m/s\u00b3]",
    "peak_wheel_rate": "peak steering-wheel rate [rad/s]",
    "muscle_effort": "muscle effort [s]",
    "peak_activation": "peak muscle activation [-]",
    "time_saturated": "time with a muscle saturated [s]",
    "time_at_max_intensity": "time at maximum go intensity [s]",
    "collision": "collision",
    "serious_conflict": "serious conflict (PET < {pet_serious:g} s)",
    "conflict": "conflict (PET < {pet_conflict:g} s)",
    "low_ttc": "minimum TTC < {ttc:g} s",
    "high_drac": "DRAC > {drac:g} m/s\u00b2",
    "foe_hard_brake": "a foe braked harder than {foe_brake:g} m/s\u00b2",
    "went_without_priority": "went without priority",
    "unsafe_gap": "went into an unsafe gap (TTA < {unsafe_gap_words})",
    "stall": "stall (no go within {stall_window:g} s)",
    "went_while_unsafe": "went while unsafe (as recorded by the run)",
    "conflict_crossing": "a crossing conflict (PET < 1.5 s or path TTC < 1.5 s)",
    "conflict_merge": "a merge conflict (PET < 1.5 s or path TTC < 1.5 s)",
    "conflict_rear_end": "a rear-end conflict (path TTC < 1.5 s)",
}

#: the report's events, in order (each a boolean per finished run; see ``run_events``)
EVENTS = (
    "collision",
    "serious_conflict",
    "conflict",
    "low_ttc",
    "high_drac",
    "conflict_crossing",
    "conflict_merge",
    "conflict_rear_end",
    "foe_hard_brake",
    "went_without_priority",
    "unsafe_gap",
    "stall",
)


def label(name: str, thresholds: SafetyThresholds | None = None) -> str:
    """The words (and unit) of a measure or event, its thresholds filled in."""
    t = thresholds or SafetyThresholds()
    words = (
        f"{t.unsafe_gap_tta:g} s"
        if t.unsafe_gap_tta is not None
        else "the movement's HCM critical gap"
    )
    return LABELS.get(name, name.replace("_", " ")).format(**vars(t), unsafe_gap_words=words)


def group_columns(df: pd.DataFrame, axes: tuple[str, ...] | list[str] = ()) -> list[str]:
    """The grouping columns present in a summary table (phenotype x coupling x scenario ...),
    then any batch axis (``axes``, e.g. ``scale`` of a demand grid) that still varies within
    those groups (an axis such as ``preset`` that only names phenotype x coupling is not one)."""
    cols = [c for c in GROUPS if c in df.columns]
    for axis in axes:
        if axis in cols or axis not in df.columns:
            continue
        varies = (
            df.groupby(cols, dropna=False)[axis].nunique(dropna=False).max() > 1
            if cols
            else df[axis].nunique(dropna=False) > 1
        )
        if varies:
            cols.append(axis)
    return cols


def _col(df: pd.DataFrame, name: str, fill: float | bool) -> pd.Series:
    if name not in df.columns:
        return pd.Series(fill, index=df.index)
    if isinstance(fill, bool):
        return df[name].astype(object).where(df[name].notna(), fill).astype(bool)
    return pd.to_numeric(df[name], errors="coerce")


def run_events(df: pd.DataFrame, thresholds: SafetyThresholds | None = None) -> pd.DataFrame:
    """One boolean column per event of ``EVENTS`` for every run of a summary table (events
    whose measures the table lacks are left out). Definitions, with ``t`` the thresholds:

    - collision: the run's one collision answer, ``collision`` (SUMO's contact or the
      footprints' overlap; ``collision_sumo`` or ``collision_footprint`` for a table from
      before it), read by :func:`drivermodel.metrics.outcome.collided`;
    - serious_conflict / conflict: ``min_pet`` < t.pet_serious / t.pet_conflict (a run with no
      PET, inf, had no road user through a zone the ego used: not a conflict);
    - low_ttc: ``min_ttc_path`` < t.ttc; high_drac: ``max_drac_path`` > t.drac (the conflict
      events' TTC and DRAC along each road user's path; ``min_ttc`` and ``max_drac``, the
      constant-heading ones, for a table without them);
    - conflict_<type> (crossing, merge, rear_end): the run had a conflict event of that SSAM
      type (``n_conflicts_<type>`` > 0, :mod:`drivermodel.metrics.encounters`);
    - foe_hard_brake: ``foe_min_accel`` < -t.foe_brake (else ``foe_hard_brakes`` > 0);
    - went_without_priority: as recorded;
    - unsafe_gap: the recorded ``went_while_unsafe`` (t.unsafe_gap_tta None); with a number,
      went and ``accepted_gap_tta`` < t.unsafe_gap_tta and the foe was not yielding
      (``accepted_gap_yielding``);
    - stall: never went, or ``wait_time`` > t.stall_window; else the recorded ``stall``.
    """
    t = thresholds or SafetyThresholds()
    c = df.columns
    out = pd.DataFrame(index=df.index)
    if {"collision", "collision_sumo", "collision_footprint"} & set(c):
        out["collision"] = pd.Series(
            [collided(r) for r in df.to_dict("records")], index=df.index, dtype=bool
        )
    if "min_pet" in c:
        pet = _col(df, "min_pet", np.nan)
        out["serious_conflict"] = pet < t.pet_serious
        out["conflict"] = pet < t.pet_conflict
    ttc = "min_ttc_path" if "min_ttc_path" in c else "min_ttc"
    if ttc in c:
        out["low_ttc"] = _col(df, ttc, np.nan) < t.ttc
    drac = "max_drac_path" if "max_drac_path" in c else "max_drac"
    if drac in c:
        out["high_drac"] = _col(df, drac, np.nan) > t.drac
    for kind in ("crossing", "merge", "rear_end"):
        if f"n_conflicts_{kind}" in c:
            out[f"conflict_{kind}"] = _col(df, f"n_conflicts_{kind}", np.nan) > 0
    if "foe_min_accel" in c:
        out["foe_hard_brake"] = _col(df, "foe_min_accel", np.nan) < -t.foe_brake
    elif "foe_hard_brakes" in c:
        out["foe_hard_brake"] = _col(df, "foe_hard_brakes", np.nan) > 0
    if "went_without_priority" in c:
        out["went_without_priority"] = _col(df, "went_without_priority", False)
    if t.unsafe_gap_tta is None and "went_while_unsafe" in c:
        out["unsafe_gap"] = _col(df, "went_while_unsafe", False)
    elif {"went", "accepted_gap_tta"} <= set(c):
        went = _col(df, "went", False)
        yielding = _col(df, "accepted_gap_yielding", False)
        gap = _col(df, "accepted_gap_tta", np.nan)
        out["unsafe_gap"] = went & (gap < t.unsafe_gap_line) & ~yielding
    if {"went", "wait_time"} <= set(c):
        went = _col(df, "went", False)
        out["stall"] = ~went | (_col(df, "wait_time", np.nan) > t.stall_window)
    elif "stall" in c:
        out["stall"] = _col(df, "stall", False)
    return out


def _reasons(df: pd.DataFrame) -> pd.Series:
    """The first criterion of each run that lost control (its ``control_lost_reason``, else
    from its ``control_lost_time_<reason>`` fields)."""
    return pd.Series(
        [r.get("control_lost_reason") or control_lost_reason(r) for r in df.to_dict("records")],
        index=df.index,
        dtype=object,
    )


def _groups(df: pd.DataFrame, cols: list[str]):
    if not cols:
        yield (), df
        return
    yield from df.groupby(cols, sort=True, dropna=False)


def metrics_table(
    df: pd.DataFrame,
    rng: np.random.Generator,
    n_boot: int = 2000,
    cols: list[str] | None = None,
    min_n: int = SafetyThresholds.min_n,
) -> pd.DataFrame:
    """Long table: one row per group and metric, with n (finite values), mean, ci_low, ci_high
    and median (of the finite values; the page shows it for ``MEDIAN_METRICS``).

    Only runs that finished (status "ok" or "collision") and kept the car count
    (:func:`~drivermodel.report.batch_folder.risk_runs`). PET and TTC of runs with no
    conflict are not finite (no value) and are left out of the mean, so their n says how many
    runs had one; ``n_inf`` counts the runs where it never happened (inf: e.g. no conflicting
    road user, an open road at the go), ``n_missing`` those without a value (nan: e.g. never
    went). No interval from fewer than ``min_n`` values (ci_low, ci_high nan).
    """
    done = risk_runs(df)
    cols = group_columns(done) if cols is None else cols
    rows = []
    for key, g in _groups(done, cols):
        key = key if isinstance(key, tuple) else (key,)
        for metric, unit in METRICS.items():
            if metric not in g.columns:
                continue
            v = pd.to_numeric(g[metric], errors="coerce").to_numpy(float)
            mean, lo, hi = bootstrap_mean_ci(v, rng, n_boot)
            if np.isfinite(v).sum() < min_n:
                lo = hi = np.nan
            rows.append(
                {
                    **dict(zip(cols, key, strict=True)),
                    "metric": metric,
                    "unit": unit,
                    "n": int(np.isfinite(v).sum()),
                    "runs": len(g),
                    "mean": mean,
                    "ci_low": lo,
                    "ci_high": hi,
                    "median": float(np.median(v[np.isfinite(v)]))
                    if np.isfinite(v).any()
                    else np.nan,
                    "n_inf": int(np.isinf(v).sum()),
                    "n_missing": int(np.isnan(v).sum()),
                }
            )
    return pd.DataFrame(rows)


def rates_table(
    df: pd.DataFrame,
    thresholds: SafetyThresholds | None = None,
    cols: list[str] | None = None,
) -> pd.DataFrame:
    """One row per group: runs, failed runs, ``control_lost`` (finished runs that lost the
    car, counted apart: out of the events' n) with ``control_lost_<reason>`` per first
    criterion, and every event's count ``<e>_k``, its n ``<e>_n`` (finished runs that kept the
    car), rate ``<e>_rate`` and Wilson (1927) 95 % interval
    ``<e>_ci_low``/``<e>_ci_high`` (nan when n < ``thresholds.min_n``: too few runs). Also
    ``no_conflicting_traffic`` (went onto an open road: no gap judged) and ``no_conflict_zone_user``
    (no road user whose path crossed or merged with the ego's: PET inf), counted, never dropped.
    The events are those of :func:`run_events`, plus ``went_while_unsafe`` as recorded.
    """
    t = thresholds or SafetyThresholds()
    cols = group_columns(df) if cols is None else cols
    rows = []
    for key, g in _groups(df, cols):
        key = key if isinstance(key, tuple) else (key,)
        finished = finished_runs(g)
        lost = lost_control(finished)
        done = finished[~lost]
        row = {**dict(zip(cols, key, strict=True)), "runs": len(g)}
        row["failed"] = int((g["status"] == "failed").sum())
        row["control_lost"] = int(lost.sum())
        reasons = _reasons(finished[lost])
        for reason in REASONS:
            row[f"control_lost_{reason}"] = int((reasons == reason).sum())
        events = run_events(done, t)
        if "went_while_unsafe" in done.columns:
            events["went_while_unsafe"] = _col(done, "went_while_unsafe", False)
        for name in events.columns:
            k, n = int(events[name].sum()), len(done)
            rate, lo, hi = wilson_ci(k, n)
            if n < t.min_n:
                lo = hi = np.nan
            row |= {f"{name}_k": k, f"{name}_n": n, f"{name}_rate": rate}
            row |= {f"{name}_ci_low": lo, f"{name}_ci_high": hi}
        if "accepted_gap_tta" in done.columns:
            row["no_conflicting_traffic"] = int(
                np.isinf(_col(done, "accepted_gap_tta", np.nan)).sum()
            )
        if "min_pet" in done.columns:
            row["no_conflict_zone_user"] = int(np.isinf(_col(done, "min_pet", np.nan)).sum())
        rows.append(row)
    return pd.DataFrame(rows)
