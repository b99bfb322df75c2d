"""Conflict events of paths that meet (metrics.encounters) against closed forms."""

from __future__ import annotations

import math

import numpy as np
import pandas as pd
import pytest

from drivermodel.metrics import MetricParams
from drivermodel.metrics.encounters import (
    EVENT_COLUMNS,
    conflict_events,
    event_summary,
    path_ttc,
    rear_end_ttc,
    travelled,
)
from drivermodel.metrics.tracks import Track

DT = 0.05  # [s]
P = MetricParams()


def straight(fid, t, x0, y0, psi, v, length=4.0, width=2.0, a=0.0) -> Track:
    """A track along a straight line from (x0, y0) at heading psi, speed v + a t (stops at 0)."""
    d = travelled(v, a, t)
    speed = np.maximum(v + a * t, 0.0)
    return Track(
        id=fid, t=t, cx=x0 + d * math.cos(psi), cy=y0 + d * math.sin(psi),
        psi=np.full(len(t), psi), speed=speed, length=length, width=width,
        accel=np.where(speed > 0, a, 0.0),
    )  # fmt: skip


def arc(fid, t, s0, v, radius=20.0, length=4.0, width=2.0) -> Track:
    """A track on the circle of ``radius`` about the origin, counter-clockwise, from arclength
    s0 at constant speed v."""
    phi = (s0 + v * t) / radius
    return Track(
        id=fid, t=t, cx=radius * np.cos(phi), cy=radius * np.sin(phi),
        psi=np.unwrap(phi + math.pi / 2), speed=np.full(len(t), v), length=length, width=width,
        accel=np.zeros(len(t)),
    )  # fmt: skip


def times(t_end: float) -> np.ndarray:
    return np.round(np.arange(0.0, t_end + DT / 2, DT), 10)


def test_travelled_stops_at_zero_speed() -> None:
    assert travelled(10.0, 0.0, 3.0) == pytest.approx(30.0)
    assert travelled(10.0, 2.0, 3.0) == pytest.approx(30.0 + 9.0)
    # from 10 m/s at -4 m/s^2 it stops after 2.5 s, 12.5 m, and stays there
    assert travelled(10.0, -4.0, 2.0) == pytest.approx(20.0 - 8.0)
    assert travelled(10.0, -4.0, 9.0) == pytest.approx(12.5)
    assert travelled(0.0, -4.0, 9.0) == 0.0


def test_rear_end_ttc_closed_forms() -> None:
    # constant speeds: gap / closing speed
    assert rear_end_ttc(20.0, 5.0, 0.0, 15.0, 0.0, 10.0) == pytest.approx(2.0, abs=1e-12)
    assert rear_end_ttc(20.0, 15.0, 0.0, 5.0, 0.0, 10.0) == math.inf  # opening
    assert rear_end_ttc(20.0, 5.0, 0.0, 15.0, 0.0, 1.5) == math.inf  # beyond the horizon
    assert rear_end_ttc(-0.1, 5.0, 0.0, 5.0, 0.0, 10.0) == 0.0  # overlapping now
    # the leader brakes at 3 m/s^2 from 12 m/s (stops after 4 s, 24 m); the follower keeps
    # 12 m/s: the gap 10 m closes when 12 tau - (12 tau - 1.5 tau^2) = 10 -> tau = sqrt(20/3)
    assert rear_end_ttc(10.0, 12.0, -3.0, 12.0, 0.0, 10.0) == pytest.approx(
        math.sqrt(20.0 / 3.0), abs=1e-12
    )
    # ... with a 40 m gap the leader stands from 4 s: 12 tau = 40 + 24 -> tau = 64 / 12
    assert rear_end_ttc(40.0, 12.0, -3.0, 12.0, 0.0, 10.0) == pytest.approx(64 / 12, abs=1e-12)
    # a follower braking to a stop short of a standing leader never reaches it
    assert rear_end_ttc(10.0, 0.0, 0.0, 6.0, -3.0, 10.0) == math.inf  # stops in 6 m


def test_crossing_pet_of_the_swept_footprints() -> None:
    # ego 4 x 2 m northbound at 5 m/s along x = 0 from y = -20; foe 4 x 2 m eastbound at
    # 10 m/s along y = 0 from x = -60. The area is the bands' overlap |x|, |y| <= 1: the ego is
    # in it while |y_e| <= 3 (t in [3.4, 4.6]), the foe while |x_f| <= 3 (t in [5.7, 6.3])
    t = times(8.0)
    ego = straight("ego", t, 0.0, -20.0, math.pi / 2, 5.0)
    foe = straight("f", t, -60.0, 0.0, 0.0, 10.0)
    zones = {"z": np.array([[-2.0, -2.0], [2.0, -2.0], [2.0, 2.0], [-2.0, 2.0]])}
    ev = conflict_events(ego, [foe], {"f": "W->E"}, zones, P)
    assert len(ev) == 1
    e = ev.iloc[0]
    assert e["type"] == "crossing" and e["angle"] == pytest.approx(90.0)
    assert e["pet"] == pytest.approx(1.1, abs=2 * P.bisect_tol)
    assert e["t"] == pytest.approx(5.7, abs=2 * P.bisect_tol)
    assert e["first"] == "ego" and e["zone"] == "z" and e["foe_movement"] == "W->E"
    assert e["ttc_min"] == math.inf and e["drac_max"] == 0.0  # they never meet
    assert bool(e["conflict"])  # 1.1 s < 1.5 s
    # the foe first: from x = -20 it is in the area for t in [1.7, 2.3] -> PET 3.4 - 2.3
    ev = conflict_events(ego, [straight("f", t, -20.0, 0.0, 0.0, 10.0)], {}, zones, P)
    assert ev.iloc[0]["pet"] == pytest.approx(1.1, abs=2 * P.bisect_tol)
    assert ev.iloc[0]["first"] == "foe" and ev.iloc[0]["zone"] == "z"


def test_crossing_ttc_and_drac_on_a_collision_course() -> None:
    # the foe from x = -40: both footprints overlap when |x_f + 10 tau| <= 3 and
    # |y_e + 5 tau| <= 3, so TTC(t) = max(3.7 - t, 3.4 - t) = 3.7 - t until contact at 3.7 s
    t = times(1.0)  # recorded until t = 1 s
    ego = straight("ego", t, 0.0, -20.0, math.pi / 2, 5.0)
    foe = straight("f", t, -40.0, 0.0, 0.0, 10.0)
    ttc, drac = path_ttc(ego, foe, t, P)
    assert ttc == pytest.approx(3.7 - t, abs=2 * P.bisect_tol)
    # DRAC: the lesser stopping deceleration, v^2 / (2 d), d travelled until the contact:
    # the ego 5^2 / (2 * 5 TTC), the foe 10^2 / (2 * 10 TTC): the ego's, 2.5 / TTC
    assert drac == pytest.approx(2.5 / (3.7 - t), rel=1e-3)


def test_path_based_ttc_follows_a_curve() -> None:
    # two 4 x 2 m cars on one circle of radius R = 20 m (centres on it, tangent), the follower
    # 15 m of arc behind at 10 m/s, the leader at 5 m/s: along their path the arc between the
    # centres shrinks at 5 m/s. The ends meet on the bisector of the two radii, inner corners
    # first, when the half-angle a between the radii has 2 cos a = (R - 1) sin a: at an arc of
    # 2 R atan(2 / (R - 1)) = 4.197 m (not 4 m: the cars are chords). A constant-heading
    # extrapolation sends them off on their tangents and gives another answer.
    t = times(4.0)  # the recorded tracks are the paths they are predicted along
    lead = arc("lead", t, 15.0, 5.0)
    follow = arc("ego", t, 0.0, 10.0)
    ttc, drac = path_ttc(follow, lead, t[:1], P)
    radius = 20.0
    expected = (15.0 - 2 * radius * math.atan(2.0 / (radius - 1.0))) / 5.0  # [s] 2.1607
    # the paths are the recorded tracks, chords of 0.25-0.5 m: within 2 ms
    assert ttc[0] == pytest.approx(expected, abs=2e-3)
    # DRAC: the follower stops within 10 * 2.2 = 22 m: 10^2 / 44
    assert drac[0] == pytest.approx(100.0 / (2 * 10.0 * ttc[0]), rel=1e-6)


def test_a_follower_on_the_ego_path_is_a_rear_end_event() -> None:
    # the ego at 5 m/s, a foe 20 m behind (centres) at 10 m/s on the same line: the 16 m gap
    # closes in 3.2 s at t = 0, 3.2 - t later; the rear-end DRAC is (10 - 5)^2 / (2 gap)
    t = times(2.0)
    ego = straight("ego", t, 0.0, 0.0, 0.0, 5.0)
    foe = straight("f", t, -20.0, 0.0, 0.0, 10.0)
    ev = conflict_events(ego, [foe], {}, {}, P)
    assert list(ev["type"]) == ["rear_end"]
    e = ev.iloc[0]
    assert math.isnan(e["pet"]) and e["first"] == "ego"
    assert e["ttc_min"] == pytest.approx(3.2 - 2.0, abs=1e-9)
    assert e["t"] == pytest.approx(2.0)
    gap = 16.0 - 5.0 * 2.0  # [m] at t = 2
    assert e["drac_max"] == pytest.approx(25.0 / (2 * gap), rel=1e-9)
    assert bool(e["conflict"])  # 1.2 s is below SSAM's 1.5 s
    s = event_summary(ev)
    assert s["n_conflicts_rear_end"] == 1 and s["min_ttc_rear_end"] == e["ttc_min"]
    assert s["min_ttc_path"] == e["ttc_min"] and s["max_drac_path"] == e["drac_max"]
    assert s["min_pet"] == math.inf and s["n_conflicts_crossing"] == 0


def test_parting_and_parallel_paths() -> None:
    # a foe beside the ego in the next lane (3.2 m apart, 2 m wide): no overlap, no event
    t = times(4.0)
    ego = straight("ego", t, 0.0, 0.0, 0.0, 10.0)
    beside = straight("b", t, 0.0, 3.2, 0.0, 10.0)
    assert conflict_events(ego, [beside], {}, {}, P).empty
    # a foe on the ego's line, 20 m behind it (it starts 2 s later), turns off 45 deg at
    # x = 20 m: the paths part; never a merge or crossing event there
    x = -30.0 + 10.0 * t
    turn = x > 20.0
    d = np.where(turn, x - 20.0, 0.0)
    fx = np.where(turn, 20.0 + d * math.cos(math.pi / 4), x)
    fy = np.where(turn, -d * math.sin(math.pi / 4), 0.0)
    psi = np.where(turn, -math.pi / 4, 0.0)
    ego_far = straight("ego", times(6.0), 0.0, 0.0, 0.0, 10.0)
    foe = Track("p", t + 2.0, fx, fy, psi, np.full(len(t), 10.0), 4.0, 2.0, np.zeros(len(t)))
    ev = conflict_events(ego_far, [foe], {}, {}, P)
    assert set(ev["type"]) <= {"rear_end"}


def test_the_table_and_summary_columns() -> None:
    empty = conflict_events(straight("ego", times(1.0), 0, 0, 0, 1.0), [], {}, {}, P)
    assert list(empty.columns) == list(EVENT_COLUMNS)
    s = event_summary(empty)
    assert s["min_pet"] == math.inf and s["n_conflicts_rear_end"] == 0
    assert s["max_drac_crossing"] == 0.0
    assert s["min_ttc_path"] == math.inf and s["max_drac_path"] == 0.0
    assert isinstance(pd.Series(s).to_dict(), dict)
