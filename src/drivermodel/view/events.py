"""The viewer's conflict events: PET, TTC and collisions of a run, placed in time and space,
from :mod:`drivermodel.metrics`' definitions."""

from __future__ import annotations

import math
from typing import Any

import numpy as np
import pandas as pd

#: [s] PETs and TTCs up to these are shown as conflict events (5 s: the upper end of the
#: thresholds used for PET and TTC in the traffic-conflict literature; the metrics' own
#: ``pet_critical`` marks the severe ones)
PET_EVENT_MAX = 5.0
TTC_EVENT_MAX = 5.0


def pet_time(ego: list[tuple[float, float]], foe: list[tuple[float, float]]) -> float | None:
    """When the PET of two occupancy lists of one zone happens [s]: the second road user's
    entry (or, if they overlap, the later entry); as :func:`drivermodel.metrics.conflict.pet`,
    the pair of intervals with the smallest PET, None if one list is empty."""
    best, when = math.inf, None
    for e_in, e_out in ego:
        for f_in, f_out in foe:
            if f_out < e_in:
                value, t = e_in - f_out, e_in  # foe first, then ego
            elif e_out < f_in:
                value, t = f_in - e_out, f_in  # ego first, then foe
            else:
                value, t = 0.0, max(e_in, f_in)
            if value < best:
                best, when = value, t
    return when


def conflict_events(
    ts: pd.DataFrame,
    foes: pd.DataFrame,
    geometry: dict,
    summary: dict,
    pet_max: float = PET_EVENT_MAX,
    ttc_max: float = TTC_EVENT_MAX,
) -> list[dict[str, Any]]:
    """PET, TTC and collision events of the run, from :mod:`drivermodel.metrics`' definitions.

    One PET event per foe and conflict zone that both used (finite PET), placed at the zone's
    centroid at the time the second road user entered it; one TTC event per foe with a finite
    minimum TTC, at the time of that minimum, midway between the two; a collision at its time.
    Only PETs up to ``pet_max`` and TTCs up to ``ttc_max`` [s] are events (a zone used again
    a minute later is no conflict). ``severe`` marks PET < ``MetricParams.pet_critical`` and
    collisions. ``ts`` is the cleaned time series (``clean_timeseries``, as ``view.data`` reads
    it).
    """
    from drivermodel.metrics.conflict import occupancy
    from drivermodel.metrics.params import MetricParams
    from drivermodel.metrics.run_metrics import foe_conflicts
    from drivermodel.metrics.tracks import foe_tracks

    p = MetricParams()
    length, width = float(summary["ego_length"]), float(summary["ego_width"])
    ego, ego_occ, conflicts = foe_conflicts(ts, foes, geometry, length, width, p, cleaned=True)
    zones = {str(z["id"]): np.asarray(z["polygon"], float) for z in geometry["conflict_zones"]}
    tracks = {t.id: t for t in foe_tracks(foes)}
    events: list[dict[str, Any]] = []
    for c in conflicts:
        for zid, value in c.pet.items():
            if not value <= pet_max:
                continue
            foe_occ = occupancy(tracks[c.foe], zones[zid], p.bisect_tol)
            t_event = pet_time(ego_occ[zid], foe_occ)
            if t_event is None:
                continue
            cx, cy = zones[zid].mean(axis=0)
            events.append(
                {
                    "kind": "PET",
                    "t": round(float(t_event), 3),
                    "value": round(float(value), 3),
                    "foe": c.foe,
                    "zone": zid,
                    "x": round(float(cx), 2),
                    "y": round(float(cy), 2),
                    "severe": bool(value < p.pet_critical),
                }
            )
        if c.min_ttc <= ttc_max and math.isfinite(c.t_min_ttc):
            t = float(c.t_min_ttc)
            ex, ey, _, _ = ego.pose(np.array([t]))
            fx, fy, _, _ = tracks[c.foe].pose(np.array([t]))
            events.append(
                {
                    "kind": "TTC",
                    "t": round(t, 3),
                    "value": round(float(c.min_ttc), 3),
                    "foe": c.foe,
                    "zone": "",
                    "x": round(float(ex[0] + fx[0]) / 2, 2),
                    "y": round(float(ey[0] + fy[0]) / 2, 2),
                    "severe": bool(c.collision),
                }
            )
        if c.collision and math.isfinite(c.t_collision):
            t = float(c.t_collision)
            ex, ey, _, _ = ego.pose(np.array([t]))
            events.append(
                {
                    "kind": "collision",
                    "t": round(t, 3),
                    "value": None,
                    "foe": c.foe,
                    "zone": "",
                    "x": round(float(ex[0]), 2),
                    "y": round(float(ey[0]), 2),
                    "severe": True,
                }
            )
    return sorted(events, key=lambda e: e["t"])
