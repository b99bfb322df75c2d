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

    One PET event per crossing or merge event of paths that meet
    (:mod:`drivermodel.metrics.encounters`, the events of ``min_pet``), placed at its conflict
    area's centre at the time the second road user entered it (its ``zone`` the run's conflict
    zone holding it, or its type); one TTC event per foe with a finite
    minimum TTC, at the time of that minimum, midway between the two; a collision at its time.
    Only PETs up to ``pet_max`` and TTCs up to ``ttc_max`` [s] are events (an area used again
    a minute later is no conflict). ``severe`` marks PET < ``MetricParams.pet_critical`` and
    collisions. ``ts`` is the cleaned time series (``clean_timeseries``, as ``view.data`` reads
    it).
    """
    from drivermodel.metrics.encounters import conflict_events as path_events
    from drivermodel.metrics.params import MetricParams
    from drivermodel.metrics.run_metrics import foe_conflicts, foe_movements, zone_polygons
    from drivermodel.metrics.tracks import foe_tracks

    p = MetricParams()
    length, width = float(summary["ego_length"]), float(summary["ego_width"])
    ego, _, conflicts = foe_conflicts(ts, foes, geometry, length, width, p, cleaned=True)
    tracks = {t.id: t for t in foe_tracks(foes)}
    ego_accel = ts["accel"].to_numpy(float) if "accel" in ts.columns else None
    areas = path_events(
        ego, list(tracks.values()), foe_movements(foes), zone_polygons(geometry), p, ego_accel
    )
    events: list[dict[str, Any]] = []
    # PET: the crossing and merge events of paths that meet (min_pet's), at the area's centre
    for e in areas[areas["type"] != "rear_end"].itertuples():
        if not e.pet <= pet_max:
            continue
        events.append(
            {
                "kind": "PET",
                "t": round(float(e.t), 3),
                "value": round(float(e.pet), 3),
                "foe": e.foe,
                "zone": e.zone or e.type,
                "x": round(float(e.x), 2),
                "y": round(float(e.y), 2),
                "severe": bool(e.pet < p.pet_critical),
            }
        )
    for c in conflicts:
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
