"""A run's outcome as every consumer shows it: the one-line run report (``drivermodel run``),
``plot``, the viewer and the report read it through these functions, from the run's summary
(``summary.json`` or a row of ``summary.parquet``), so they give one answer.

- :func:`shown_status`: ``"failed"``, ``"control_lost"``, ``"collision"`` or ``"ok"``. The
  summary's own ``status`` (``ok`` / ``collision`` / ``failed``, kept as it was: a batch's
  bookkeeping and the exit code read it) says whether the run finished and SUMO saw the ego
  collide; a run with a footprint-only collision is shown as ``collision`` too, and a run
  that lost the car (``control_lost``, :mod:`drivermodel.metrics.control`) is
  shown as ``control_lost`` instead of ``ok`` or ``collision``, because what followed the loss
  is the model's failure to drive, not the driver's risk (the report counts such runs apart).
- :func:`control_lost_text`: when and why, in words ("" when the car was kept).
- :func:`collided`: the one collision answer (issue 24): the summary's ``collision`` (SUMO's
  contact or the footprints' overlap, :mod:`drivermodel.metrics.collision`), or for a summary
  from before it, ``collision_sumo`` or ``collision_footprint``; :func:`collision_text` says
  it in words with its source, phase and time. A run that collided is shown as ``collision``
  whichever of the two saw it.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import Any

from drivermodel.metrics.control import control_lost_reason
from drivermodel.metrics.thresholds import ControlLostThresholds

#: the shown statuses, from the worst
STATUSES = ("failed", "control_lost", "collision", "ok")


def _flag(v: Any) -> bool:
    """A summary's flag: True, 1 or "true"; None, nan and missing are False."""
    if isinstance(v, str):
        return v.strip().lower() in ("true", "1")
    if v is None or (isinstance(v, float) and math.isnan(v)):
        return False
    return bool(v)


def control_lost(summary: Mapping[str, Any]) -> bool:
    """Whether the run lost the car (its ``control_lost``; False for runs from before it)."""
    return _flag(summary.get("control_lost"))


def shown_status(summary: Mapping[str, Any]) -> str:
    """One of :data:`STATUSES` (module docstring); a status other than ok / collision (e.g.
    a batch table's "missing") is passed through."""
    status = str(summary.get("status") or "failed")
    if status not in ("ok", "collision"):
        return status
    if control_lost(summary):
        return "control_lost"
    return "collision" if collided(summary) else "ok"


def collided(summary: Mapping[str, Any]) -> bool:
    """The one collision answer of a run (module docstring)."""
    v = summary.get("collision")
    if v is not None and not (isinstance(v, float) and math.isnan(v)):
        return _flag(v)
    return _flag(summary.get("collision_sumo")) or _flag(summary.get("collision_footprint"))


#: the words of a ``collision_phase``
PHASE_WORDS = {"approaching": "approaching", "turning": "turning", "after_exit": "after the exit"}


def collision_text(summary: Mapping[str, Any]) -> str:
    """ "yes (footprint, after the exit, t=45.20 s)" or "no": the one collision answer in words
    with what the summary says of its source, phase and time."""
    if not collided(summary):
        return "no"
    source = summary.get("collision_source")
    if not source:  # a summary from before collision_source
        sumo = _flag(summary.get("collision_sumo"))
        foot = _flag(summary.get("collision_footprint"))
        source = "both" if sumo and foot else "sumo" if sumo else "footprint"
    parts = [{"both": "SUMO and footprint", "sumo": "SUMO"}.get(str(source), str(source))]
    phase = summary.get("collision_phase")
    if phase:
        parts.append(PHASE_WORDS.get(str(phase), str(phase)))
    t = summary.get("t_collision")
    if isinstance(t, int | float) and math.isfinite(t):
        parts.append(f"t={float(t):.2f} s")
    return f"yes ({', '.join(parts)})"


def reason_words(reason: str, thresholds: ControlLostThresholds | None = None) -> str:
    """The words of a ``control_lost_reason``, with its threshold."""
    th = thresholds or ControlLostThresholds()
    return {
        "lane": f"out of its lane by more than {th.lane_excess:g} m",
        "offroad": "off the road",
        "qp_infeasible": (
            f"the arm's activation QP infeasible for more than {th.qp_infeasible:g} s"
        ),
    }.get(reason, reason or "unknown")


def control_lost_text(summary: Mapping[str, Any]) -> str:
    """ "control lost at t=41.12 s: <why>", or "" when the run kept the car."""
    if not control_lost(summary):
        return ""
    reason = summary.get("control_lost_reason") or control_lost_reason(summary)
    t = summary.get("control_lost_time")
    when = f" at t={float(t):.2f} s" if isinstance(t, int | float) and math.isfinite(t) else ""
    return f"control lost{when}: {reason_words(str(reason))}"
