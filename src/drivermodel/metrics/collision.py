"""One collision definition (issue 24): did the ego collide, seen how, and in which phase.

A run has a ``collision`` when SUMO reported the ego in a collision (``collision_sumo``:
physical contact, ``--collision.mingap-factor 0``) or the ego's footprint overlapped a foe's
(``collision_footprint``, :mod:`.conflict`); either alone is a collision. The two fields stay
as they were (an interface); ``collision`` is the one answer, which every consumer reads
through :func:`drivermodel.metrics.outcome.collided`.

- ``collision_source``: ``"sumo"``, ``"footprint"``, ``"both"``, or "" (no collision).
- ``t_collision`` [s]: the earlier of SUMO's report (``t_collision_sumo``) and the footprints'
  first overlap (``t_collision_footprint``); nan without a collision.
- ``collision_phase``: where the ego was at ``t_collision``, from the trace's ``phase`` at
  the last sample at or before it: ``"approaching"`` (driving up or waiting at its line,
  before the go), ``"turning"`` (from the go to the junction exit) or ``"after_exit"`` (past
  the junction exit, ``path_s`` > ``junction_exit_s``, or after the trace ends: the ego was
  handed back to SUMO on its exit lane); "" without a collision.
"""

from __future__ import annotations

import math

import numpy as np
import pandas as pd

#: the phases of a collision, in the order of a run
PHASES = ("approaching", "turning", "after_exit")
_OF_TRACE = {"approaching": "approaching", "waiting": "approaching", "turning": "turning"}


def _finite(v: float | None) -> float:
    return float(v) if v is not None and math.isfinite(float(v)) else math.nan


def collision_phase(ts: pd.DataFrame, geometry: dict, t: float) -> str:
    """The phase (:data:`PHASES`) of the ego at time ``t`` [s] of the (cleaned) trace."""
    times = ts["t"].to_numpy(float)
    if not len(times) or t > times[-1] + 1e-9:
        return "after_exit"  # no sample left: handed back to SUMO after its exit
    i = max(int(np.searchsorted(times, t + 1e-9, side="right")) - 1, 0)
    phase = _OF_TRACE.get(str(ts["phase"].iloc[i]), "after_exit")
    exit_s = geometry.get("junction_exit_s")
    if phase == "turning" and exit_s is not None and "path_s" in ts:
        if float(ts["path_s"].iloc[i]) > float(exit_s):
            phase = "after_exit"
    return phase


def collision_fields(
    collision_sumo: bool,
    t_collision_sumo: float | None,
    collision_footprint: bool,
    t_collision_footprint: float | None,
    ts: pd.DataFrame,
    geometry: dict,
) -> dict[str, bool | float | str]:
    """``collision``, ``collision_source``, ``collision_phase`` and ``t_collision`` [s] of
    one run (module docstring) from its two collision records and its cleaned trace."""
    sumo, foot = bool(collision_sumo), bool(collision_footprint)
    source = "both" if sumo and foot else "sumo" if sumo else "footprint" if foot else ""
    times = [_finite(t_collision_sumo) if sumo else math.nan]
    times.append(_finite(t_collision_footprint) if foot else math.nan)
    finite = [t for t in times if math.isfinite(t)]
    t = min(finite) if finite else math.nan
    phase = collision_phase(ts, geometry, t) if source and math.isfinite(t) else ""
    return {
        "collision": bool(source),
        "collision_source": source,
        "collision_phase": phase,
        "t_collision": t,
    }
