"""The viewer's data: one run folder read into a compact, JSON-ready payload.

Everything comes from the run folder's files (``summary.json``, ``timeseries.parquet``,
``foes.parquet``, ``geometry.json``, ``scenario.toml``); nothing is simulated. Samples are
decimated to the display rate by keeping recorded samples (no interpolation), so every value
the viewer shows is one the run recorded. Numbers are rounded to what a screen can show
(positions to 1 cm, angles to 1 mrad) to keep a 60 s run's viewer small.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from drivermodel.errors import InputError
from drivermodel.metrics.outcome import (
    collision_text,
    control_lost,
    control_lost_text,
    shown_status,
)
from drivermodel.sim.run_files import RUN_FILES
from drivermodel.view.events import PET_EVENT_MAX, TTC_EVENT_MAX, conflict_events
from drivermodel.view.events import pet_time as pet_time  # re-exported

EXPECTED = "a run folder written by `drivermodel run` (" + ", ".join(RUN_FILES) + ")"

#: time series shown by the decision panel and the readouts: column -> decimals kept
SERIES_DECIMALS = {
    "speed": 3,
    "accel": 3,
    "wheel_angle": 4,
    "wheel_target": 4,
    "wheel_rate": 3,
    "pedal": 3,
    "lateral_offset": 3,
    "path_s": 2,
    "gap_tta": 3,
    "gap_distance": 2,
    "dv": 4,
    "drift": 4,
    "coupling_drift": 4,
    "bound_upper": 4,
    "bound_lower": 4,
    "go_signal": 4,
    "x_rel": 3,
    "lat_acc": 3,
}
#: flags (0/1 per frame)
FLAG_COLUMNS = ("go", "right_of_way", "attending", "qp_fallback")
#: [frames/s] the highest display rate (the densest traces record every 1 ms body step)
MAX_FPS = 1000.0
#: gap TTA shown up to this [s] (the evidence is capped far below it; inf = no road user)
TTA_DISPLAY_CAP = 30.0


def check_run_dir(run_dir: str | Path) -> Path:
    """The run folder as a Path, or an :class:`InputError` naming what is missing."""
    run_dir = Path(run_dir)
    if not run_dir.is_dir():
        raise InputError(run_dir, "folder", "<missing>", EXPECTED)
    for name in RUN_FILES:  # one that is there but not a regular file: its reader says so
        if not (run_dir / name).exists():
            raise InputError(run_dir, name, "<missing>", EXPECTED)
    return run_dir


def _num(values: Any, decimals: int) -> list[float | None]:
    """Rounded floats with nan/inf as None (JSON has neither)."""
    a = pd.to_numeric(pd.Series(values), errors="coerce").to_numpy(dtype=float)
    a = np.round(a, decimals)
    return [None if not math.isfinite(v) else float(v) for v in a]


def _flag(values: Any) -> list[int]:
    s = pd.Series(values).astype(object)
    return [1 if (v is not None and not pd.isna(v) and bool(v)) else 0 for v in s]


def frame_times(ts_t: np.ndarray, foe_t: np.ndarray, fps: float) -> np.ndarray:
    """The display frames: recorded sample times, at most ``fps`` per second of run time.

    The union of the ego's and the foes' sample times (the foes go on being recorded after
    the ego is handed back to SUMO), thinned so consecutive frames are >= 1/fps apart.
    """
    times = np.unique(np.round(np.concatenate([ts_t, foe_t]).astype(float), 6))
    if len(times) == 0:
        return times
    keep = [0]
    step = 1.0 / fps - 1e-6
    for i in range(1, len(times)):
        if times[i] - times[keep[-1]] >= step:
            keep.append(i)
    return times[np.asarray(keep)]


def _nearest_index(times: np.ndarray, frames: np.ndarray, tol: float) -> np.ndarray:
    """For each frame, the index of the sample at that time (within ``tol`` [s]) or -1."""
    if len(times) == 0:
        return np.full(len(frames), -1)
    j = np.clip(np.searchsorted(times, frames), 0, len(times) - 1)
    j0 = np.clip(j - 1, 0, len(times) - 1)
    pick = np.where(np.abs(times[j0] - frames) < np.abs(times[j] - frames), j0, j)
    return np.where(np.abs(times[pick] - frames) <= tol, pick, -1)


def _zone_hits(
    cx: np.ndarray,
    cy: np.ndarray,
    psi: np.ndarray,
    length: float,
    width: float,
    zones: list[np.ndarray],
) -> bool:
    """Whether a road user's footprint (centres [m], headings [rad], size [m]) ever overlaps
    one of the zone polygons, at its samples."""
    from drivermodel.metrics.footprint import rect_corners, rects_hit_polygon

    rects = rect_corners(cx, cy, psi, length, width)
    return any(bool(rects_hit_polygon(rects, z).any()) for z in zones)


def _geometry_payload(geometry: dict) -> dict[str, Any]:
    def pts(a: Any) -> list[list[float]]:
        return np.round(np.asarray(a, float), 2).tolist()

    ref = np.asarray(geometry["reference_path"], float)
    s = np.asarray(geometry.get("path_s") or [], float)
    out: dict[str, Any] = {
        "lanes": {k: pts(v) for k, v in geometry["lanes"].items()},
        "lane_widths": geometry.get("lane_widths") or {},
        "zones": [
            {"id": str(z["id"]), "polygon": pts(z["polygon"])} for z in geometry["conflict_zones"]
        ],
        "reference_path": pts(ref),
        "junction": pts(geometry["junction_polygon"]) if geometry.get("junction_polygon") else [],
        "stop_line": None,
    }
    if len(s) == len(ref) and len(ref) > 1 and geometry.get("stop_line_s") is not None:
        s0 = float(geometry["stop_line_s"])
        x, y = np.interp(s0, s, ref[:, 0]), np.interp(s0, s, ref[:, 1])
        k = int(np.clip(np.searchsorted(s, s0), 1, len(s) - 1))
        d = ref[k] - ref[k - 1]
        out["stop_line"] = {
            "x": round(float(x), 2),
            "y": round(float(y), 2),
            "heading": round(float(math.atan2(d[1], d[0])), 4),
        }
    return out


def _read_run(run_dir: Path) -> tuple[dict, pd.DataFrame, pd.DataFrame, dict, pd.DataFrame]:
    """A finished run's summary, time series as recorded, foes, geometry and the time series
    with an ego pose (:func:`~drivermodel.metrics.run_metrics.clean_timeseries`), each file
    read and checked by :func:`drivermodel.sim.run_files.read_run`."""
    from drivermodel.metrics.run_metrics import clean_timeseries
    from drivermodel.sim.run_files import read_run, read_summary

    summary = read_summary(run_dir)
    if summary.get("status") == "failed":
        raise InputError(
            run_dir,
            "summary.json status",
            "failed",
            "a finished run (status ok or collision); this run failed: "
            + str(summary.get("message", "")),
        )
    summary, raw, foes, geometry = read_run(run_dir)
    ts = clean_timeseries(raw)
    for key in ("ego_length", "ego_width"):
        value = summary.get(key)
        if not (isinstance(value, int | float) and 0 < value < 1e3):
            raise InputError(run_dir / "summary.json", key, value, "a length [m] in (0, 1000)")
    return summary, raw, foes, geometry, ts


def _foes_payload(
    foes: pd.DataFrame, frames: np.ndarray, geometry: dict
) -> tuple[list[dict[str, Any]], dict[str, int]]:
    """The foes on the frame grid, and each foe's index in that list by id; role "conflicting"
    if its footprint ever entered a conflict zone, "other" if not."""
    zones = [np.asarray(z["polygon"], float) for z in geometry["conflict_zones"]]
    foe_list: list[dict[str, Any]] = []
    ids: dict[str, int] = {}
    if len(foes):
        fkey = np.round(foes["t"].to_numpy(float), 6)
        fidx = _nearest_index(frames, fkey, 1e-6)
        f = foes.assign(_frame=fidx)
        f = f[f["_frame"] >= 0]
        for fid, g in f.sort_values(["_frame"]).groupby("id", sort=False):
            g = g.drop_duplicates("_frame")
            fr = g["_frame"].to_numpy(int)
            n = int(fr[-1] - fr[0] + 1)
            full = pd.DataFrame(index=np.arange(fr[0], fr[-1] + 1))
            full = full.join(g.set_index("_frame")[["x", "y", "psi"]])
            ln, wd = float(g["length"].iloc[0]), float(g["width"].iloc[0])
            role = (
                "conflicting"
                if zones
                and _zone_hits(
                    g["x"].to_numpy(float),
                    g["y"].to_numpy(float),
                    g["psi"].to_numpy(float),
                    ln,
                    wd,
                    zones,
                )
                else "other"
            )
            ids[str(fid)] = len(foe_list)
            foe_list.append(
                {
                    "id": str(fid),
                    "length": ln,
                    "width": wd,
                    "role": role,
                    "f0": int(fr[0]),
                    "n": n,
                    "x": _num(full["x"], 2),
                    "y": _num(full["y"], 2),
                    "psi": _num(full["psi"], 3),
                }
            )
    return foe_list, ids


#: the summary's fields the viewer shows
META_KEYS = (
    "run_id",
    "scenario",
    "driver",
    "phenotype",
    "coupling",
    "preset",
    "seed",
    "status",
    "message",
    "network",
    "t_arrive",
    "t_go",
    "wait_time",
    "decision_time",
    "accepted_gap_tta",
    "min_pet",
    "min_ttc",
    "max_drac",
    "collision_sumo",
    "collision_footprint",
    "swing_width",
    "control_lost",
    "control_lost_time",
    "control_lost_reason",
    "collision",
    "collision_source",
    "collision_phase",
    "t_collision",
)


def _meta(summary: dict, fps: float, dt_rec: float, columns: list[str]) -> dict[str, Any]:
    """The run's description: the summary's fields (non-finite numbers as JSON can hold them),
    the display rate, the recorded step [s] and the recorded columns."""
    meta = {k: summary.get(k) for k in META_KEYS if k in summary}
    for k, v in list(meta.items()):
        if isinstance(v, float) and not math.isfinite(v):
            meta[k] = None if math.isnan(v) else ("inf" if v > 0 else "-inf")
    # what the run's outcome is, as every consumer shows it (drivermodel.metrics.outcome)
    meta["status_shown"] = shown_status(summary)
    meta["control_lost_text"] = control_lost_text(summary)
    meta["collision_text"] = collision_text(summary)
    meta["fps"] = fps
    meta["recorded_step"] = round(dt_rec, 6)
    meta["columns"] = columns
    meta["pet_event_max"], meta["ttc_event_max"] = PET_EVENT_MAX, TTC_EVENT_MAX
    return meta


def lost_event(summary: dict, ego: dict[str, Any]) -> list[dict[str, Any]]:
    """The moment the run lost the car (``control_lost_time``), as an event where the ego was
    at its nearest frame; [] when it kept the car."""
    t = summary.get("control_lost_time")
    if not control_lost(summary) or not isinstance(t, int | float) or not math.isfinite(t):
        return []
    xs = [(abs(tf - t), x, y) for tf, x, y in zip(ego["t"], ego["cx"], ego["cy"], strict=True)]
    near = min((e for e in xs if e[1] is not None), default=None)
    return [
        {
            "kind": "control lost",
            "t": round(float(t), 3),
            "value": None,
            "foe": str(summary.get("control_lost_reason") or ""),
            "zone": "",
            "x": near[1] if near else 0.0,
            "y": near[2] if near else 0.0,
            "severe": True,
        }
    ]


def build_payload(run_dir: str | Path, fps: float = 20.0) -> dict[str, Any]:
    """The viewer's payload of a run folder: frames, ego, foes, series, geometry, events, arms.

    ``fps`` is the display rate [1/s]: frames are recorded samples at most 1/fps apart.
    Raises :class:`InputError` for a folder that is not a finished run.
    """
    from drivermodel.view.arms import arm_payload

    if not (math.isfinite(fps) and 0 < fps <= MAX_FPS):
        raise InputError(None, "--fps", fps, f"a number in (0, {MAX_FPS:g}] [frames/s]")
    run_dir = check_run_dir(run_dir)
    summary, raw, foes, geometry, ts = _read_run(run_dir)
    ts_t = ts["t"].to_numpy(float)
    foe_t = foes["t"].to_numpy(float) if len(foes) else np.zeros(0)
    frames = frame_times(ts_t, foe_t, fps)
    dt_rec = float(np.median(np.diff(ts_t))) if len(ts_t) > 1 else 1.0 / fps
    tol = 0.5 * min(dt_rec, 1.0 / fps) + 1e-6
    ei = _nearest_index(np.round(ts_t, 6), frames, tol)
    have = ei >= 0
    sel = ts.iloc[np.where(have, ei, 0)].reset_index(drop=True)

    def per_frame(values: list[Any], fill: Any = None) -> list[Any]:
        return [v if h else fill for v, h in zip(values, have, strict=True)]

    length, width = float(summary["ego_length"]), float(summary["ego_width"])
    psi = sel["psi"].to_numpy(float)
    if {"front_x", "front_y"} <= set(sel.columns):  # the footprint's centre, as metrics.tracks
        cx = sel["front_x"].to_numpy(float) - 0.5 * length * np.cos(psi)
        cy = sel["front_y"].to_numpy(float) - 0.5 * length * np.sin(psi)
    else:
        cx, cy = sel["x"].to_numpy(float), sel["y"].to_numpy(float)
    ego = {
        "length": length,
        "width": width,
        "present": [int(h) for h in have],
        "cx": per_frame(_num(cx, 2)),
        "cy": per_frame(_num(cy, 2)),
        "psi": per_frame(_num(psi, 3)),
        "x": per_frame(_num(sel["x"], 2)),  # [m] centre of gravity (the trail)
        "y": per_frame(_num(sel["y"], 2)),
    }
    ego_at = {"t": frames.tolist(), "cx": ego["cx"], "cy": ego["cy"]}
    series = {c: per_frame(_num(sel[c], d)) for c, d in SERIES_DECIMALS.items() if c in sel}
    if "gap_tta" in series:
        tta = sel["gap_tta"].to_numpy(float)
        series["gap_tta"] = per_frame(_num(np.where(tta > TTA_DISPLAY_CAP, np.nan, tta), 3))
    flags = {c: per_frame(_flag(sel[c]), 0) for c in FLAG_COLUMNS if c in sel}
    phases = [str(p) for p in sel["phase"]]
    names = list(dict.fromkeys(p for p, h in zip(phases, have, strict=True) if h))
    phase_index = [names.index(p) if h else -1 for p, h in zip(phases, have, strict=True)]

    foe_list, ids = _foes_payload(foes, frames, geometry)
    judged = sel["gap_foe"] if "gap_foe" in sel else [""] * len(sel)
    gap = [ids.get(str(g), -1) if h else -1 for g, h in zip(judged, have, strict=True)]
    for k in set(gap) - {-1}:
        foe_list[k]["role"] = "conflicting"  # the driver judged its gap

    return {
        "meta": _meta(summary, fps, dt_rec, list(raw.columns)),
        "t": [round(float(t), 4) for t in frames],
        "phase": {"names": names, "index": phase_index},
        "ego": ego,
        "series": series,
        "flags": flags,
        "gap_foe": gap,
        "foes": foe_list,
        "geometry": _geometry_payload(geometry),
        "events": sorted(
            conflict_events(ts, foes, geometry, summary) + lost_event(summary, ego_at),
            key=lambda e: e["t"],
        ),
        "arms": arm_payload(run_dir, sel, have),
    }
