"""Control lost: a run whose car left its lane, left the road, or whose arm could not be solved.

A run has *lost control* (issue 23) at the first moment one of these holds; the thresholds and
their reasoning are :class:`drivermodel.metrics.thresholds.ControlLostThresholds`:

- ``"lane"``: the ego is out of its lane by more than ``lane_excess`` (1 m). Its lane is the
  band of one lane width around the reference path (the path runs along the lane centres of
  its approach, the junction and its exit), so the car's side is beyond the lane's edge by
  ``|lateral_offset| + ego_width / 2 - lane_width / 2``: with a 3.2 m lane and a 1.8 m car the
  car is inside its lane up to 0.7 m of offset and control is lost beyond 1.7 m. The lane
  width is that of the exit edge's lanes in ``geometry["lane_widths"]`` (the narrowest), else
  ``MetricParams.lane_width``. ``lane_excess_max`` [m] is the largest such excess of the run
  (negative: the car stayed that far inside its lane).
- ``"offroad"``: a footprint corner is beyond the road's edge (the union of the lanes and the
  junction's outline, as ``offroad_distance`` of :mod:`.manoeuvre`) by more than
  ``offroad`` [m].
- ``"qp_infeasible"``: the arm's activation QP was infeasible (its least-squares fallback,
  ``qp_fallback``) without a break for longer than ``qp_infeasible`` (0.1 s). The coupled
  driver records, per sample, the longest spell of consecutive fallback solves since the
  previous sample (``qp_fallback_spell`` [s], solves times the arm's control period) and when
  it began (``qp_fallback_spell_start`` [s]), so a spell is measured at the QP's own rate
  whatever the trace's sampling; control is lost when the spell passes the threshold, at its
  start + the threshold. A trace with only the ``qp_fallback`` flag (run folders from before
  these columns) counts consecutive flagged samples, each standing for the time to the next
  sample. ``qp_fallback_longest`` [s] is the run's longest spell (nan: no QP, e.g. the
  baseline driver, to which only the lane and road criteria apply).

Times are simulation times [s]; between two samples a lane or road crossing is interpolated
linearly. ``control_lost_time`` is nan and ``control_lost_reason`` "" when control was kept;
``control_lost_time_<reason>`` says when each criterion was crossed (nan: never), so a run
that lost its QP and then its lane shows both. The metrics are numbers and flags; the summary's
``control_lost_reason`` (text) is :func:`control_lost_reason` of them.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import Any

import numpy as np
import pandas as pd

from drivermodel.metrics.footprint import points_in_polygon
from drivermodel.metrics.manoeuvre import lane_depths_per_corner
from drivermodel.metrics.params import MetricParams
from drivermodel.metrics.thresholds import ControlLostThresholds
from drivermodel.metrics.tracks import Track
from drivermodel.polyline import Polyline

#: the reasons, in the order they are checked when two happen at the same time
REASONS = ("lane", "offroad", "qp_infeasible")
#: [s] slack of the QP spell comparison (spells are whole multiples of the arm's period)
_SPELL_SLACK = 1e-9


def lane_width(geometry: dict, p: MetricParams) -> float:
    """[m] The width of the ego's lane: the narrowest lane of its exit edge, else the default."""
    exit_edge = geometry.get("exit_edge")
    widths = geometry.get("lane_widths") or {}
    mine = [
        float(w) for lane, w in widths.items() if exit_edge and lane.startswith(f"{exit_edge}_")
    ]
    return min(mine) if mine else p.lane_width


def _first_crossing(t: np.ndarray, value: np.ndarray, limit: float) -> float:
    """[s] The first time ``value`` exceeds ``limit`` (linear between samples); nan if never."""
    over = np.flatnonzero(np.nan_to_num(value, nan=-np.inf) > limit)
    if not len(over):
        return math.nan
    j = int(over[0])
    if j == 0 or not np.isfinite(value[j - 1]) or value[j] == value[j - 1]:
        return float(t[j])
    f = (limit - value[j - 1]) / (value[j] - value[j - 1])
    return float(t[j - 1] + f * (t[j] - t[j - 1]))


def lane_excess(ts: pd.DataFrame, geometry: dict, ego_width: float, p: MetricParams) -> np.ndarray:
    """[m] Per sample, how far the ego's side is beyond its lane's edge (negative: inside)."""
    if "lateral_offset" in ts and ts["lateral_offset"].notna().any():
        offset = ts["lateral_offset"].to_numpy(float)
    elif geometry.get("reference_path"):
        path = Polyline(np.asarray(geometry["reference_path"], float))
        _, offset = path.project_many(ts[["x", "y"]].to_numpy(float), ends="extend")
    else:
        return np.full(len(ts), np.nan)
    return np.abs(offset) + 0.5 * ego_width - 0.5 * lane_width(geometry, p)


def offroad_excess(ego: Track, geometry: dict, p: MetricParams) -> np.ndarray:
    """[m] Per sample, how far the footprint's farthest corner is beyond the road (<= 0: on it)."""
    lanes = geometry.get("lanes") or {}
    if not lanes or not len(ego.t):
        return np.full(len(ego.t), np.nan)
    corners = ego.corners()
    beyond = -lane_depths_per_corner(corners, lanes, geometry.get("lane_widths") or {}, p)
    if geometry.get("junction_polygon"):
        inside = points_in_polygon(corners, np.asarray(geometry["junction_polygon"], float))
        beyond = np.where(inside, -np.inf, beyond)
    return beyond.max(-1)


def qp_spells(ts: pd.DataFrame) -> tuple[np.ndarray, np.ndarray] | None:
    """Per sample, the longest QP fallback spell [s] since the previous sample and its start
    [s] (nan: none); None for a trace without the QP's columns (a driver without an arm)."""
    if "qp_fallback_spell" in ts:
        spell = np.nan_to_num(ts["qp_fallback_spell"].to_numpy(float), nan=0.0)
        start = ts["qp_fallback_spell_start"].to_numpy(float)
        return spell, start
    if "qp_fallback" not in ts:
        return None
    # the flag only: consecutive flagged samples, each standing for the time to the next one
    t = ts["t"].to_numpy(float)
    flag = ts["qp_fallback"].astype(object).where(ts["qp_fallback"].notna(), False)
    flag = flag.astype(bool).to_numpy()
    dt = np.append(np.diff(t), np.diff(t)[-1]) if len(t) > 1 else np.zeros(len(t))
    spell, start = np.zeros(len(t)), np.full(len(t), np.nan)
    run, since = 0.0, math.nan
    for i in range(len(t)):
        run, since = (run + dt[i], since if run > 0 else t[i]) if flag[i] else (0.0, math.nan)
        spell[i], start[i] = run, since
    return spell, start


def control_lost_metrics(
    ts: pd.DataFrame,
    ego: Track,
    geometry: dict,
    ego_width: float,
    p: MetricParams,
    thresholds: ControlLostThresholds | None = None,
) -> dict[str, float | bool]:
    """``control_lost``, ``control_lost_time`` [s] (the first criterion's),
    ``control_lost_time_<reason>`` [s] per criterion of :data:`REASONS` (nan: never),
    ``lane_excess_max`` [m] and ``qp_fallback_longest`` [s] of one run (module docstring);
    :func:`control_lost_reason` names the first criterion.

    ``ts`` is the cleaned time series (``run_metrics.clean_timeseries``), ``ego`` its track.
    """
    th = thresholds or ControlLostThresholds()
    t = ts["t"].to_numpy(float)
    lane = lane_excess(ts, geometry, ego_width, p)
    road = offroad_excess(ego, geometry, p)
    when = {
        "lane": _first_crossing(t, lane, th.lane_excess),
        "offroad": _first_crossing(t, road, th.offroad),
        "qp_infeasible": math.nan,
    }
    spells = qp_spells(ts)
    longest = math.nan
    if spells is not None:
        spell, start = spells
        longest = float(spell.max()) if len(spell) else 0.0
        over = np.flatnonzero(spell > th.qp_infeasible + _SPELL_SLACK)
        if len(over):
            j = int(over[0])
            t0 = start[j] if np.isfinite(start[j]) else t[j] - spell[j]
            when["qp_infeasible"] = float(t0 + th.qp_infeasible)
    first = min((when[r] for r in REASONS), default=math.nan, key=_nan_last)
    finite_lane = lane[np.isfinite(lane)]
    return {
        "control_lost": math.isfinite(first),
        "control_lost_time": first,
        **{f"control_lost_time_{r}": when[r] for r in REASONS},
        "lane_excess_max": float(finite_lane.max()) if len(finite_lane) else math.nan,
        "qp_fallback_longest": longest,
    }


def _nan_last(v: float) -> float:
    return v if math.isfinite(v) else math.inf


def control_lost_reason(m: Mapping[str, Any]) -> str:
    """The first criterion a run crossed (``"lane"``, ``"offroad"``, ``"qp_infeasible"``;
    the first of :data:`REASONS` on a tie), from its ``control_lost_time_<reason>`` fields
    (a metrics dict or a summary, where nan is None); "" when control was kept."""
    times = [(_time(m.get(f"control_lost_time_{r}")), k, r) for k, r in enumerate(REASONS)]
    hits = [h for h in times if math.isfinite(h[0])]
    return min(hits)[2] if hits else ""


def _time(v: Any) -> float:
    try:
        return float(v) if v is not None else math.nan
    except (TypeError, ValueError):
        return math.nan
