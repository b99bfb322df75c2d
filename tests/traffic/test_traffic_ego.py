"""The ego's state along its path (traffic/ego.py), without SUMO: where it starts, when it is at
its stop line or has entered, and when it is aligned for the hand-back. The SUMO commands
themselves are tested through the session (test_traffic_session.py)."""

from __future__ import annotations

import pytest

from drivermodel.traffic.config import Ego, TrafficConfig
from drivermodel.traffic.ego import (
    ALIGN_HEADING,
    ALIGN_LATERAL,
    ENTRY_TOLERANCE,
    STOP_LINE_SETBACK,
    SumoEgo,
)
from drivermodel.traffic.site import junction_site


def _ego(net_file, approach_distance: float = 0.0) -> SumoEgo:
    ego = Ego(approach_distance=approach_distance)
    config = TrafficConfig(net_file=net_file, ego=ego)
    site = junction_site(str(net_file), ego.approach, ego.turn, ego.approach_distance)
    return SumoEgo(config, site)


def test_it_starts_behind_its_stop_line_or_approach_distance_before_it(net) -> None:
    at_line = _ego(net("allway_stop"))
    path = at_line.path
    assert at_line.start_s() == pytest.approx(path.stop_line_s - STOP_LINE_SETBACK, abs=1e-12)
    x, y, h = at_line.initial_pose()
    px, py = path.point_at(path.stop_line_s - STOP_LINE_SETBACK)
    assert (x, y, h) == pytest.approx((px, py, path.heading_at(at_line.start_s())))
    assert at_line.pose == (x, y, h) and at_line.s == at_line.start_s()
    assert at_line.at_stop_line() and not at_line.entered()
    up = _ego(net("allway_stop"), approach_distance=40.0)
    assert up.start_s() == pytest.approx(up.path.stop_line_s - 40.0, abs=1e-12)
    assert not up.at_stop_line()  # 40 m out: beyond the 2 m tolerance


def test_at_the_stop_line_and_entered_follow_the_tolerances(net) -> None:
    ego = _ego(net("twoway_stop"))
    line, tol = ego.path.stop_line_s, ego.config.stop_line_tolerance
    cases = [
        (line - tol - 0.01, False, False),
        (line - tol, True, False),
        (line, True, False),
        (line + ENTRY_TOLERANCE, True, False),
        (line + ENTRY_TOLERANCE + 0.01, False, True),
    ]
    for s, at, entered in cases:
        ego.s = s
        assert (ego.at_stop_line(), ego.entered()) == (at, entered), s


def test_hand_back_waits_until_it_is_aligned_on_the_exit_lane(net) -> None:
    ego = _ego(net("allway_stop"))
    path, length = ego.path, ego.config.ego.vtype.length
    s = path.junction_exit_s + length + 1.0  # rear bumper 1 m onto the exit lane
    heading = path.heading_at(s)
    x, y = path.point_at(s)
    for s_, lateral, h in [
        (path.junction_exit_s + length - 0.1, 0.0, heading),  # rear still in the junction
        (s, 1.01 * ALIGN_LATERAL, heading),
        (s, -1.01 * ALIGN_LATERAL, heading),
        (s, 0.0, heading + 1.01 * ALIGN_HEADING),
        (s, 0.0, heading - 1.01 * ALIGN_HEADING),
    ]:
        # not aligned: no SUMO command (an aligned ego is handed back in test_traffic_session)
        ego.s, ego.lateral, ego.pose = s_, lateral, (float(x), float(y), h)
        assert ego.hand_back() is False and not ego.handed_back
