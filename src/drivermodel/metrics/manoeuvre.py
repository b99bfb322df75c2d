"""Manoeuvre metrics of the turn: swing width, encroachment, duration, peaks, muscle effort.

Definitions:

- ``swing_width``: the maximum |lateral offset| [m] of the ego's centre of gravity from the
  reference turn path (``geometry.json`` ``reference_path``) during the "turning" phase,
  computed here from (x, y) and the path polyline. ``swing_out`` / ``swing_in``: the largest
  offset to the right (outside of a left turn) / to the left (cutting the corner), >= 0.
- ``opposing_encroachment``: the deepest [m] any footprint corner gets into a lane listed in
  ``geometry["opposing_lanes"]`` (lane half width minus the corner's distance to that lane's
  centreline), after the ego leaves its waiting phase; ``opposing_time`` [s] the time spent
  with any corner in such a lane. nan where the geometry names no opposing lanes.
- ``offroad_distance``: the farthest [m] any footprint corner gets beyond the road, where the
  road is the union of the lanes (centreline +- half width, ``geometry["lane_widths"]`` or
  ``MetricParams.lane_width``) and ``geometry["junction_polygon"]`` if given; ``offroad_time``.
  A lane is the set of points within half its width of its centreline (so its ends are
  rounded, which matters only where a lane ends away from the junction).
- ``turn_duration``: from the first "turning" sample to the ego passing ``junction_exit_s``
  along the path (linearly interpolated), else to the first "exited" sample; nan if never.
- ``peak_lat_acc`` [m/s^2], ``peak_lat_jerk`` [m/s^3] (finite differences of lat_acc),
  ``peak_wheel_rate`` [rad/s]: maxima of the absolute values over the run.
- ``muscle_effort`` = integral of sum_m a_m^2 dt [s] over the ``act_<muscle>`` columns
  (trapezoidal); ``peak_activation`` [-]; ``time_saturated`` [s]: time with any activation
  >= ``MetricParams.saturation``. nan for drivers without muscles.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from drivermodel.metrics.footprint import distance_to_polyline, points_in_polygon
from drivermodel.metrics.params import MetricParams
from drivermodel.metrics.tracks import Track
from drivermodel.polyline import Polyline


def _peak(values: np.ndarray) -> float:
    """max |value| over the finite values; nan if there is none."""
    v = np.abs(values[np.isfinite(values)])
    return float(v.max()) if len(v) else np.nan


def _durations(t: np.ndarray) -> np.ndarray:
    """Time [s] each sample stands for (forward differences, the last repeats the previous)."""
    if len(t) < 2:
        return np.zeros(len(t))
    dt = np.diff(t)
    return np.append(dt, dt[-1])


def manoeuvre_metrics(
    ts: pd.DataFrame, ego: Track, geometry: dict, p: MetricParams
) -> dict[str, float | bool | int]:
    """The manoeuvre metrics of one run (see the module docstring)."""
    t = ts["t"].to_numpy(float)
    phase = ts["phase"].astype(str).to_numpy()
    turning = phase == "turning"
    moved = (phase != "waiting") & (phase != "approaching")  # from the go on
    out: dict[str, float | bool | int] = {}

    if turning.any() and geometry.get("reference_path"):
        xy = ts[["x", "y"]].to_numpy(float)[turning]
        _, off = Polyline(np.asarray(geometry["reference_path"])).project_many(xy, ends="clamp")
        out["swing_width"] = float(np.abs(off).max())
        out["swing_out"] = float(max(0.0, -off.min()))
        out["swing_in"] = float(max(0.0, off.max()))
    else:
        out["swing_width"] = out["swing_out"] = out["swing_in"] = np.nan

    lanes = geometry.get("lanes") or {}
    widths = geometry.get("lane_widths") or {}
    dur = _durations(t)
    corners = ego.corners()[moved]
    opposing = [lane for lane in geometry.get("opposing_lanes") or [] if lane in lanes]
    if opposing and len(corners):
        sub = {lane: lanes[lane] for lane in opposing}
        depth = lane_depths_per_corner(corners, sub, widths, p).max(-1)
        out["opposing_encroachment"] = float(max(0.0, depth.max()))
        out["opposing_time"] = float(dur[moved][depth > 0].sum())
    else:
        out["opposing_encroachment"] = out["opposing_time"] = np.nan
    if lanes and len(corners):
        beyond = -lane_depths_per_corner(corners, lanes, widths, p)
        if geometry.get("junction_polygon"):
            inside = points_in_polygon(corners, np.asarray(geometry["junction_polygon"], float))
            beyond = np.where(inside, -np.inf, beyond)
        worst = beyond.max(-1)
        out["offroad_distance"] = float(max(0.0, worst.max()))
        out["offroad_time"] = float(dur[moved][worst > 0].sum())
    else:
        out["offroad_distance"] = out["offroad_time"] = np.nan

    out["turn_duration"] = _turn_duration(ts, geometry)
    lat = ts["lat_acc"].to_numpy(float) if "lat_acc" in ts else np.full(len(t), np.nan)
    out["peak_lat_acc"] = _peak(lat)
    # finite differences between consecutive samples (nan where either has no value)
    out["peak_lat_jerk"] = _peak(np.diff(lat) / np.diff(t)) if len(t) > 1 else np.nan
    rate = ts["wheel_rate"].to_numpy(float) if "wheel_rate" in ts else np.full(len(t), np.nan)
    out["peak_wheel_rate"] = _peak(rate)

    act_cols = [c for c in ts.columns if c.startswith("act_")]
    if act_cols:
        a = ts[act_cols].to_numpy(float)
        out["muscle_effort"] = float(np.trapezoid((a**2).sum(1), t))
        out["peak_activation"] = float(a.max())
        out["time_saturated"] = float(dur[(a >= p.saturation).any(1)].sum())
    else:
        out["muscle_effort"] = out["peak_activation"] = out["time_saturated"] = np.nan
    return out


def lane_depths_per_corner(
    corners: np.ndarray, lanes: dict, widths: dict, p: MetricParams
) -> np.ndarray:
    """Per corner, the largest penetration [m] into any lane (negative: that far off all lanes)."""
    depth = np.full(corners.shape[:-1], -np.inf)
    for lane, line in lanes.items():
        half = 0.5 * float(widths.get(lane, p.lane_width))
        depth = np.maximum(depth, half - distance_to_polyline(corners, line))
    return depth


def _turn_duration(ts: pd.DataFrame, geometry: dict) -> float:
    t = ts["t"].to_numpy(float)
    phase = ts["phase"].astype(str).to_numpy()
    idx = np.flatnonzero(phase == "turning")
    if not len(idx):
        return np.nan
    i0 = idx[0]
    if "junction_exit_s" in geometry and "path_s" in ts:
        s = ts["path_s"].to_numpy(float)
        s_exit = float(geometry["junction_exit_s"])
        past = np.flatnonzero(s[i0:] >= s_exit)
        if len(past):
            j = i0 + past[0]
            if j > i0 and s[j] > s[j - 1]:
                t_exit = t[j - 1] + (s_exit - s[j - 1]) / (s[j] - s[j - 1]) * (t[j] - t[j - 1])
            else:
                t_exit = t[j]
            return float(t_exit - t[i0])
    exited = np.flatnonzero(phase[i0:] == "exited")
    return float(t[i0 + exited[0]] - t[i0]) if len(exited) else np.nan
