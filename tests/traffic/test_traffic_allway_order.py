"""The four-way stop as a driver sees it, in real SUMO: the ego's place in the arrival order in
scripted cases, the start forecast of standing road users against what SUMO's cars then do,
and a violator seen by its kinematics."""

from __future__ import annotations

import math

import numpy as np
import pytest

from drivermodel.traffic.config import Ego, Flow, TrafficConfig, Vehicle
from drivermodel.traffic.session import TrafficSession

EGO_TIME = 3.0  # [s] the ego is inserted (and arrives) at its stop line


def _session(net_file, vehicles=(), **kw) -> TrafficSession:
    cfg = TrafficConfig(
        net_file=net_file,
        ego=Ego(insert_time=EGO_TIME),
        vehicles=tuple(vehicles),
        courtesy_timeout=kw.pop("courtesy_timeout", 1e3),
        **kw,
    )
    return TrafficSession(cfg, np.random.default_rng(3))


def _stand(ts: TrafficSession) -> None:
    """One traffic step with the ego standing where it is."""
    x, y, h = ts.ego_initial_pose()
    ts.move_ego(x, y, h, 0.0)
    ts.step()


def _watch(ts: TrafficSession, foe_id: str, until: float) -> list[tuple[float, bool, bool]]:
    """(time, ego has the right of way, foe held) per step while the ego stands."""
    rows = []
    while ts.time < until:
        _stand(ts)
        rows.append((ts.time, ts.perceive().ego_has_right_of_way, foe_id in ts.held_foes))
    return rows


def _foe(approach: str, depart: float, movement: str = "through") -> Vehicle:
    # standing at its stop line (front 0.5 m behind it) from ``depart``
    return Vehicle(approach=approach, movement=movement, depart=depart, distance=0.5, speed=0.0)


def test_ego_first_holds_a_crossing_car_that_arrives_later(net) -> None:
    foe = _foe("E2C", depart=EGO_TIME + 2.0)  # 2 s after the ego: no tie
    with _session(net("allway_stop"), [foe]) as ts:
        rows = _watch(ts, foe.sumo_id(0), 12.0)
        assert ts.ego_arrival == pytest.approx(EGO_TIME, abs=0.11)
        assert ts.arrivals[foe.sumo_id(0)] > ts.ego_arrival + 1.0
        assert all(row for _, row, _ in rows)  # the ego's turn throughout
        assert rows[-1][2]  # the crossing car waits for it


def test_ego_second_behind_a_crossing_car_that_arrived_first(net) -> None:
    foe = _foe("W2C", depart=0.5)  # from the ego's left, 2.5 s before it
    with _session(net("allway_stop"), [foe]) as ts:
        rows = _watch(ts, foe.sumo_id(0), 15.0)
        t_arr = ts.arrivals[foe.sumo_id(0)]
        assert t_arr < ts.ego_arrival - 1.0
        assert not any(held for _, _, held in rows)  # it goes first, never held
        no_row = [t for t, row, _ in rows if not row]
        assert no_row and no_row[0] == pytest.approx(rows[0][0])  # not the ego's turn at first
        assert rows[-1][1]  # once it has crossed, the ego's turn


@pytest.mark.parametrize(
    ("approach", "foe_first"),
    [("E2C", True), ("W2C", False)],  # on the ego's right it goes first; on its left, not
)
def test_simultaneous_arrival_yield_to_the_right(net, approach: str, foe_first: bool) -> None:
    foe = _foe(approach, depart=EGO_TIME + 0.4)  # 0.4 s after the ego: a tie
    with _session(net("allway_stop"), [foe]) as ts:
        rows = _watch(ts, foe.sumo_id(0), EGO_TIME + 2.0)
        assert abs(ts.arrivals[foe.sumo_id(0)] - ts.ego_arrival) < 1.0
        after = [(row, held) for t, row, held in rows if t > ts.arrivals[foe.sumo_id(0)] + 0.1]
        assert after
        assert all(row == (not foe_first) for row, _ in after)
        assert all(held == (not foe_first) for _, held in after)


def test_simultaneous_arrival_with_the_oncoming_through_car(net) -> None:
    foe = _foe("N2C", depart=EGO_TIME + 0.4)  # oncoming: the left-turning ego yields
    with _session(net("allway_stop"), [foe]) as ts:
        rows = _watch(ts, foe.sumo_id(0), 14.0)
        tie = [row for t, row, _ in rows if ts.arrivals[foe.sumo_id(0)] < t < EGO_TIME + 1.5]
        assert tie and not any(tie)
        assert not any(held for _, _, held in rows)
        assert rows[-1][1]  # it has gone through: the ego's turn


def test_a_standing_car_with_priority_is_seen_with_its_start_forecast(net) -> None:
    """The road user that stands at its line and goes first has a finite forecast arrival, and
    is not yielding: before the forecasts it had an infinite TTA and was invisible."""
    foe = _foe("W2C", depart=0.5)
    with _session(net("allway_stop"), [foe], allway_stop_wait=3.0) as ts:
        _stand(ts)
        obs = [o for o in ts.perceive().conflicts if o.foe_id == foe.sumo_id(0)]
        assert obs and all(o.forecast and not o.yielding for o in obs)
        assert all(0.0 < o.tta < 10.0 for o in obs)


def test_start_forecast_against_sumo(net) -> None:
    """Forecast vs actual arrival of foes that start from their stop line.

    Each conflicting foe is forecast at the step it first stands at its stop line; its actual
    arrival is the first step its front is inside the zone. The ego stands at its line without
    ever going and lets every foe go first (a 0.05 s courtesy timeout), so the foes keep SUMO's
    own all-way-stop order among themselves, which the driver's forecast does not know (a foe
    may wait for another). Measured (seed 3, 300 s, 1200 veh/h): 69 arrivals, median error
    (actual - forecast) +0.70 s, 57 % within 1.5 s, 10-90 % range -0.07 to +4.2 s: the
    forecast errs early rather than late (the safe side); the long tail is foes waiting for
    other foes. The test asks |median| <= 1.0 s and at least half within 1.5 s.
    """
    flows = tuple(
        Flow(approach=a, movement="through", veh_per_hour=300.0) for a in ("E2C", "W2C", "N2C")
    ) + (Flow(approach="N2C", movement="left", veh_per_hour=300.0),)
    cfg = dict(flows=flows, courtesy_timeout=0.05, end_time=400.0)
    with _session(net("allway_stop"), **cfg) as ts:
        forecast: dict[tuple[str, str], float] = {}
        actual: dict[tuple[str, str], float] = {}
        seen: set[str] = set()
        while ts.time < 300.0:
            _stand(ts)
            snap = ts.perceive()
            arrivals = ts.arrivals
            for o in snap.conflicts:
                key = (o.foe_id, o.zone_id)
                if o.foe_id in arrivals and o.foe_id not in seen and o.forecast:
                    forecast.setdefault(key, ts.time + o.tta)
                if o.inside and key in forecast:
                    actual.setdefault(key, ts.time)
            seen |= {o.foe_id for o in snap.conflicts if o.foe_id in arrivals}
        err = np.array([actual[k] - forecast[k] for k in actual])
    assert len(err) >= 60
    assert abs(float(np.median(err))) <= 1.0, np.median(err)
    assert np.mean(np.abs(err) <= 1.5) >= 0.5


def test_a_violator_is_seen_by_its_kinematics(net) -> None:
    """A violator that rolls through at speed is seen with its real time to arrival
    (distance / speed, nothing forecast), and reaches the zone when that said."""
    v = Vehicle(
        approach="E2C", movement="through", depart=EGO_TIME + 1.0, distance=60.0, speed=13.9,
        violator=True,
    )  # fmt: skip
    with _session(net("allway_stop"), [v]) as ts:
        predicted: list[tuple[float, float]] = []
        t_inside = None
        while ts.time < EGO_TIME + 10.0 and t_inside is None:
            _stand(ts)
            for o in ts.perceive().conflicts:
                if o.foe_id != v.sumo_id(0) or o.zone_id != _first_zone(ts, o.foe_id):
                    continue
                if o.inside:
                    t_inside = ts.time
                else:
                    assert not o.forecast and not o.yielding
                    # d / v, or (Krauss dawdling: it speeds up again) its accelerating time
                    assert o.tta == pytest.approx(o.distance / o.speed, rel=0.01)
                    predicted.append((ts.time, ts.time + o.tta))
        assert t_inside is not None and len(predicted) > 10
        # it never slowed for the stop: it arrived when its kinematics said, to within 0.3 s
        # (SUMO's Krauss dawdling, sigma 0.5, varies its speed by a few per cent)
        assert all(abs(t_inside - p) <= 0.3 for _, p in predicted)


def _first_zone(ts: TrafficSession, foe_id: str) -> str:
    movement = ts.foe_path_states()[foe_id].movement
    zones = [z for z in ts.conflict_zones if z.foe_paths[0].movement == movement]
    return min(zones, key=lambda z: z.foe_paths[0].s_entry).id


def test_tie_rule_headings_from_the_network(net) -> None:
    """The session derives the tie rule from the approaches' directions."""
    with _session(net("allway_stop")) as ts:
        ties = ts.tie_priority
        assert ties["E2C->C2W"] and not ties["W2C->C2E"] and ties["N2C->C2S"]
        assert not ties["N2C->C2E"]  # the oncoming left turner does not go before the ego
        assert math.isfinite(ts.ego_initial_speed)
