"""The thresholds of the safety measures of a batch report, in one place, with their sources.

Every event rate of ``drivermodel report`` is "a run whose measure crosses a threshold"; the
thresholds are the fields of :class:`SafetyThresholds`. They can be overridden in a batch file
(``[report.thresholds]``, kept in the batch folder's ``batch.toml``) and on the report command
(``--threshold NAME=VALUE``, which wins). :func:`thresholds_from` validates either into the
dataclass, with the usual one-line :class:`~drivermodel.errors.InputError`.

The per-run metrics themselves (PET, TTC, DRAC, the foes' lowest acceleration, the accepted
gap, the wait) are defined in :mod:`drivermodel.metrics.conflict` and
:mod:`drivermodel.metrics.decision`; the report only compares them with these thresholds.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, fields, replace
from pathlib import Path
from typing import Any

from drivermodel.errors import InputError
from drivermodel.metrics.params import MetricParams

_METRIC_DEFAULTS = MetricParams()

#: SUMO's SSM device default PET threshold (MSDevice_SSM.cpp, DEFAULT_THRESHOLD_PET = 2 s;
#: https://sumo.dlr.de/docs/Simulation/Output/SSM_Device.html); selectable as pet_conflict
SUMO_SSM_PET = 2.0  # [s]


@dataclass(frozen=True)
class ControlLostThresholds:
    """When a run has lost the car (``control_lost``, :mod:`drivermodel.metrics.control`).

    The criteria are issue 23's ("leaves its lane by more than 1 m, leaves the road, or the
    activation QP is infeasible for more than 0.1 s"); a run crosses one when its measure is
    strictly beyond the value. They are applied when a run's metrics are computed, not by the
    report, which counts the runs that crossed one apart from the phenotype risk rates.
    """

    # out of its lane by more than 1 m: the car's side beyond its lane's edge. Inside its lane
    # a 1.8 m car in a 3.2 m lane has 0.7 m of offset either way (issue 23's in-lane test); a
    # wide or fast turn may use the whole lane, but 1 m beyond its edge more than half the
    # car's width (0.9 m) is in the next lane or off the road: not a turn a driver in control
    # of the car makes
    lane_excess: float = 1.0  # [m]
    # leaves the road: a footprint corner beyond the road's edge (the union of the lanes,
    # centreline +- half width, and the junction's outline). A roadway departure begins when
    # the vehicle "leaves the traveled way" (FHWA's definition of a roadway departure crash),
    # so any distance counts. The road's edge is SUMO's lane polyline +- half its width; runs
    # that kept the car measured 0.0 m (2026-12-25, seed 1: allway_stop.toml's baseline,
    # coupled_twoway.toml neutral and conservative, coupled_allway.toml neutral)
    offroad: float = 0.0  # [m]
    # the activation QP infeasible without a break for more than 0.1 s: ten 10 ms arm control
    # periods, longer than the muscles' activation and deactivation time constants (Arm26:
    # 0.01 / 0.04 s), so the torque shortfall has had time to act on the wheel; issue 23's
    # value (a spell of this length is 10 solves: not lost; 11: lost)
    qp_infeasible: float = 0.1  # [s]


@dataclass(frozen=True)
class SafetyThresholds:
    """Thresholds of the report's event rates. A run is an event when its measure is strictly
    beyond the threshold (``<`` for times, ``>`` for decelerations)."""

    # serious conflict: PET (Allen, Shin & Cooper 1978) below 1 s; a common "serious" cut in
    # the surrogate-safety literature (reviewed in Archer 2005, ch. 3), not a standard
    pet_serious: float = 1.0  # [s]
    # conflict: PET below 1.5 s (Gettman & Head 2003, FHWA-RD-03-050, "Surrogate safety
    # measures from traffic simulation models", the SSAM PET cut); SUMO's SSM device uses 2 s
    # (SUMO_SSM_PET), selectable with pet_conflict = 2.0
    pet_conflict: float = 1.5  # [s]
    # minimum TTC below 1.5 s: Gettman & Head (2003), SSAM's default maximum TTC of a conflict
    # (SUMO's SSM device logs from TTC < 3 s, a wider net)
    ttc: float = 1.5  # [s]
    # DRAC above 3.35 m/s^2: Archer (2005, KTH thesis "Indicators for traffic safety assessment
    # and prediction", after Cooper & Ferguson 1976); SUMO's SSM default is 3 m/s^2
    drac: float = 3.35  # [m/s^2]
    # a foe within MetricParams.interaction_radius of the ego brakes harder than 3 m/s^2 (its
    # lowest acceleration, ``foe_min_accel``, below -3 m/s^2); MetricParams.hard_brake, just
    # below the 3.4 m/s^2 that AASHTO's Green Book (2018, sec. 3.2.2) assumes most drivers
    # can brake comfortably. Foes that stop at their own stop line brake too: at an all-way
    # stop this rate counts those stops as well
    foe_brake: float = _METRIC_DEFAULTS.hard_brake  # [m/s^2]
    # went into an unsafe gap. None (the default): the run's own ``went_while_unsafe``, a go
    # while a road user that does not yield to the ego was due at a conflict zone sooner than
    # the movement's HCM critical gap (MetricParams.unsafe_gap_tta, documented there: 7.1 s
    # for a left turn from a stopped minor road); a number: accepted gap TTA below it while the
    # foe was not yielding, one threshold for every movement
    unsafe_gap_tta: float | None = None  # [s]
    # stall: no go within this long after arriving at the stop line (MetricParams.stall_window)
    stall_window: float = _METRIC_DEFAULTS.stall_window  # [s]
    # intervals: no interval (CI) is shown for fewer runs (or pairs) than this
    min_n: int = 5  # [-]

    @property
    def unsafe_gap_line(self) -> float:
        """[s] where the unsafe gap is drawn: the threshold, or HCM's minor-road left turn."""
        if self.unsafe_gap_tta is not None:
            return self.unsafe_gap_tta
        return _METRIC_DEFAULTS.unsafe_gap_tta(None)

    def rows(self) -> list[tuple[str, float | None, str]]:
        """(name, value, what it means) of every threshold, for the report's definitions."""
        return [(f.name, getattr(self, f.name), _MEANING[f.name]) for f in fields(self)]


_MEANING = {
    "pet_serious": "serious conflict: minimum PET below this [s] (surrogate-safety literature)",
    "pet_conflict": (
        "conflict: minimum PET below this [s] (Gettman & Head 2003: 1.5 s; SUMO SSM: 2.0 s)"
    ),
    "ttc": "minimum TTC below this [s] (Gettman & Head 2003)",
    "drac": "maximum DRAC imposed on a foe above this [m/s^2] (Archer 2005, Cooper 1976)",
    "foe_brake": "a foe near the ego braked harder than this [m/s^2]",
    "unsafe_gap_tta": (
        "went into a gap with TTA below this, the foe not yielding [s] (none: the run's own "
        "went_while_unsafe, against its movement's HCM critical gap)"
    ),
    "stall_window": "stall: no go within this long after arriving at the line [s]",
    "min_n": "no interval from fewer runs or pairs than this [-]",
}

NAMES = tuple(f.name for f in fields(SafetyThresholds))


def _value(file: str | Path | None, field: str, name: str, raw: Any) -> float | int:
    if name == "min_n":
        if isinstance(raw, str) and raw.strip().isdigit():
            raw = int(raw)
        ok = type(raw) is int and raw >= 2
        if not ok:
            raise InputError(file, field, raw, "a whole number >= 2")
        return raw
    if isinstance(raw, str):
        try:
            raw = float(raw)
        except ValueError:
            raise InputError(file, field, raw, "a finite number >= 0") from None
    ok = isinstance(raw, int | float) and not isinstance(raw, bool) and math.isfinite(raw)
    if not ok or raw < 0:
        raise InputError(file, field, raw, "a finite number >= 0")
    return float(raw)


def thresholds_from(
    overrides: dict[str, Any] | None,
    file: str | Path | None = None,
    prefix: str = "report.thresholds.",
    base: SafetyThresholds | None = None,
) -> SafetyThresholds:
    """``base`` (default: the defaults) with ``overrides`` applied, each validated."""
    out = base or SafetyThresholds()
    if overrides is None:
        return out
    if not isinstance(overrides, dict):
        raise InputError(file, prefix.rstrip("."), overrides, "a table of name = value")
    values: dict[str, Any] = {}
    for name, raw in overrides.items():
        if name not in NAMES:
            accepted = f"a threshold name ({', '.join(NAMES)})"
            raise InputError(file, f"{prefix}{name}", raw, accepted)
        values[name] = _value(file, f"{prefix}{name}", name, raw)
    return replace(out, **values)


def parse_cli_thresholds(items: list[str] | None) -> dict[str, str]:
    """``["pet_conflict=2.0", ...]`` from ``--threshold`` into a dict (validated later)."""
    out: dict[str, str] = {}
    for item in items or []:
        name, sep, value = item.partition("=")
        if not sep or not name.strip():
            raise InputError(None, "--threshold", item, f"NAME=VALUE with NAME in {NAMES}")
        out[name.strip()] = value.strip()
    return out
