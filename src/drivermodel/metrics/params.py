"""Thresholds and criteria of the run metrics, in one frozen dataclass."""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class MetricParams:
    """Every threshold that a metric depends on. Defaults are the values the reports use.

    Decision criteria
        ``went_while_unsafe``: the driver went while the first conflicting road user was closer
        than the movement's critical gap (:meth:`unsafe_gap_tta`) in time to the conflict zone
        and not yielding (the yield test follows ``drivermodel.traffic.perception``). The
        thresholds are HCM 2010's base critical headways t_c,base for a two-way stop-controlled
        intersection with a two-lane major street (HCM 2010 ch. 19, Exh. 19-10): a left turn
        from the major road 4.1 s, a left turn from the stop-controlled minor road 7.1 s
        (through 6.5 s, right 6.2 s from the minor road). Major-road through and right
        movements have priority and no critical gap (threshold 0). Every approach of an
        all-way stop stops, so its movements take the minor-road values. For comparison, in
        the human left-turn data (Zgonnikov et al. 2022, ``shared/data/gap_acceptance``) p(go)
        at a 4 s gap is 0.23 (0.02 / 0.18 / 0.47 at 90 / 120 / 150 m), at 5 s 0.44 and at 6 s 0.63.
        ``safe_gap_tta`` (default None) overrides the thresholds with one value for every
        movement.
        ``stall``: no go within ``stall_window`` seconds of arriving at the stop line (a run that
        ends earlier without going also counts as stalled). ``stall_after_turn``: no go within
        ``turn_stall_window`` seconds of the ego's turn (the right of way) at the stop line.
    """

    # decision
    safe_gap_tta: float | None = None  # [s] one threshold for every movement (None: HCM's)
    critical_gap_left_major: float = 4.1  # [s] HCM 2010 Exh. 19-10, left turn from major road
    critical_gap_left_minor: float = 7.1  # [s] HCM 2010 Exh. 19-10, left turn from minor road
    critical_gap_through_minor: float = 6.5  # [s] HCM 2010 Exh. 19-10, through from minor road
    critical_gap_right_minor: float = 6.2  # [s] HCM 2010 Exh. 19-10, right turn from minor road
    yield_decel: float = 0.5  # [m/s^2] braking at least this hard may count as yielding
    yield_margin: float = 1.0  # [m] a yielding foe's stopping point may be this far into the zone
    stall_window: float = 30.0  # [s] no go within this long after arrival = stall
    turn_stall_window: float = 10.0  # [s] no go within this long after its turn = stalled
    stop_tol: float = 1.0  # [m] ego within this of the stop line counts as at the stop line
    v_stopped: float = 0.1  # [m/s] slower than this counts as stopped (as the baseline driver)
    # conflict
    ttc_horizon: float = 10.0  # [s] constant-velocity extrapolation horizon of TTC
    ttc_dt: float = 0.05  # [s] step of the TTC search before bisection
    pet_critical: float = 1.5  # [s] PET below this (or a collision) = went into a conflict
    hard_brake: float = 3.0  # [m/s^2] foe deceleration at or above this = hard braking
    interaction_radius: float = 50.0  # [m] foes farther from the ego are not interacting
    # conflict events (metrics.encounters): SSAM's types by the conflict angle (Gettman et
    # al. 2008, FHWA-HRT-08-051): rear-end below 30 deg, crossing above 85 deg, lane change
    # (merge) between, SSAM 2's configurable thresholds (J. Bared, FHWA, "Surrogate Safety
    # Assessment Model (SSAM)" presentation; SSAM 1 used 2 and 45 deg)
    rear_end_angle: float = 30.0  # [deg]
    crossing_angle: float = 85.0  # [deg]
    # an event is a conflict below either: TTC 1.5 s, SSAM's default maximum TTC (Gettman &
    # Head 2003); PET 1.5 s, the report's conflict threshold (SafetyThresholds.pet_conflict)
    conflict_ttc: float = 1.5  # [s]
    conflict_pet: float = 1.5  # [s]
    # manoeuvre
    lane_width: float = 3.2  # [m] default lane width where geometry.json gives none (SUMO default)
    saturation: float = 0.95  # [-] activation at or above this counts as saturated
    bisect_tol: float = 1e-4  # [s] time resolution of refined zone entries/exits and TTC

    def unsafe_gap_tta(self, movement: str | None) -> float:
        """[s] Accepted gaps shorter than this are unsafe for ``movement``
        (``"<left|through|right>_from_<major|minor>"``, :func:`metrics.road.movement_class`;
        None or unknown: the minor-road left turn, the scenarios' main movement)."""
        if self.safe_gap_tta is not None:
            return self.safe_gap_tta
        return {
            "left_from_major": self.critical_gap_left_major,
            "through_from_major": 0.0,  # priority movement: no gap to accept
            "right_from_major": 0.0,
            "through_from_minor": self.critical_gap_through_minor,
            "right_from_minor": self.critical_gap_right_minor,
        }.get(movement or "", self.critical_gap_left_minor)
