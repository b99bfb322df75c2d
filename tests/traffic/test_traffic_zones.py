"""Turn paths and conflict zones from the networks' lane shapes (sumolib, no simulation)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from drivermodel.traffic import geometry as geo
from drivermodel.traffic import network as nw
from drivermodel.traffic.config import (
    Ego,
    Flow,
    TrafficConfig,
    VType,
    exit_edge,
    net_edges,
    read_net,
)

ALL_EDGES = {"S2C", "C2S", "N2C", "C2N", "E2C", "C2E", "W2C", "C2W"}


def test_net_edges_and_exit_edges(net) -> None:
    f = net("allway_stop")
    assert net_edges(f) == ALL_EDGES
    assert exit_edge(f, "S2C", "left") == "C2W"
    assert exit_edge(f, "S2C", "through") == "C2N"
    assert exit_edge(f, "S2C", "right") == "C2E"
    assert exit_edge(f, "W2C", "left") == "C2N"
    for approach, turn in [("S2X", "left"), ("C2S", "left"), ("S2C", "uturn")]:
        with pytest.raises(ValueError):
            exit_edge(f, approach, turn)


def test_left_turn_path_geometry(net) -> None:
    p = nw.turn_path(net("allway_stop"), "S2C", "C2W")
    assert p.lanes == ("S2C_0", ":C_8_0", "C2W_0")
    assert p.exit_edge == "C2W"
    assert p.stop_line_s == pytest.approx(30.0)
    # Junction C has radius="12.0" (intersection.nod.xml) and 3.2 m lanes, so netconvert ends
    # every approach edge (= its stop line) 3.2 m (the cross road's two lanes) + 12 m (the corner
    # radius) = 15.2 m from the centre; lane centres are 1.6 m (half a lane) right of the axes.
    # The path starts 30 m (APPROACH_LENGTH) before the stop line: y = -15.2 - 30.
    np.testing.assert_allclose(p.point_at(0.0), [1.6, -45.2], atol=1e-9)
    np.testing.assert_allclose(p.point_at(p.stop_line_s), [1.6, -15.2], atol=1e-9)
    np.testing.assert_allclose(p.point_at(p.junction_exit_s), [-15.2, 1.6], atol=1e-9)
    np.testing.assert_allclose(p.point_at(p.length), [-200.0, 1.6], atol=1e-9)
    assert p.heading_at(10.0) == pytest.approx(math.pi / 2)
    assert p.heading_at(p.length - 1.0) == pytest.approx(math.pi)
    # internal lane :C_8_0 length as stored by netconvert (length="27.26"; 20 points on the
    # curve). Sanity: a quarter circle from (1.6, -15.2) to (-15.2, 1.6) about the corner
    # (-15.2, -15.2) has radius 16.8 m and length 16.8 * pi / 2 = 26.4 m; netconvert's curve is
    # a Bezier that cuts in towards the centre, so it is a little longer than that arc.
    assert p.junction_exit_s - p.stop_line_s == pytest.approx(27.26, abs=0.01)
    assert 16.8 * math.pi / 2 < p.junction_exit_s - p.stop_line_s < 16.8 * math.pi / 2 * 1.05
    # (-50, 2.6) is 1 m right of the C2W lane centre (y = 1.6), 50 - 15.2 = 34.8 m along it
    s, lat = p.project(-50.0, 2.6)
    assert s == pytest.approx(p.junction_exit_s + 34.8, abs=1e-6) and lat == pytest.approx(-1.0)


def test_priority_left_turn_has_two_internal_lanes(net) -> None:
    p = nw.turn_path(net("priority"), "W2C", "C2N")
    assert p.lanes == ("W2C_0", ":C_11_0", ":C_13_0", "C2N_0")
    assert len(p.lane_offsets) == 4 and p.lane_offsets[1] == pytest.approx(p.stop_line_s)


def test_left_turn_conflicts_with_the_expected_movements(net) -> None:
    f = net("allway_stop")
    p = nw.turn_path(f, "S2C", "C2W")
    zones = nw.conflict_zones(f, p)
    foes = {z.foe_paths[0].movement for z in zones}
    # crossings: opposing through, both directions of the cross road, the cross road's left
    # turners; merges into C2W. The opposing left turn N2C->C2E is no foe (below).
    assert foes == {
        "N2C->C2S", "E2C->C2S", "W2C->C2E", "W2C->C2N", "E2C->C2W", "N2C->C2W",
    }  # fmt: skip
    mv = {m.id: m for m in nw.movements(f)}
    for z in zones:
        # both spans lie within the internal lanes (stop line to exit lane start)
        assert p.stop_line_s <= z.ego_s_entry < z.ego_s_exit <= p.junction_exit_s + 1e-9
        span = z.foe_paths[0]
        foe = mv[span.movement]
        assert foe.stop_line_s <= span.s_entry < span.s_exit <= foe.lane_offsets[-1] + 1e-9
        assert len(z.polygon) >= 3 and geo.polygon_area(z.polygon) > 0.0
        assert z.foe_lanes == span.lanes


def test_opposing_left_turns_pass_each_other(net) -> None:
    """With a 12 m corner radius the two opposing left turns (S2C->C2W on :C_8_0, N2C->C2E on
    :C_2_0) bend round the centre on opposite sides of it (each is a ~16.8 m radius curve about
    its own corner) and pass each other: their lane-wide footprints never meet, so there is no
    conflict zone between them. Checked on the dense lane shapes, and SUMO's own request
    table agrees (netconvert no longer lists the links as foes)."""
    f = net("allway_stop")
    n = read_net(f)
    ego, opp = n.getLane(":C_8_0"), n.getLane(":C_2_0")
    a = geo.resample(np.array([q[:2] for q in ego.getShape()]), 0.01)
    b = geo.resample(np.array([q[:2] for q in opp.getShape()]), 0.01)
    gap = float(np.sqrt(((a[:, None, :] - b[None, :, :]) ** 2).sum(axis=2)).min())
    half_sum = 0.5 * (ego.getWidth() + opp.getWidth())  # [m] footprints touch below this
    assert gap > half_sum + 3.0  # 7.4 m between centrelines: > 3 m between the lane edges
    mv = {m.id: m for m in nw.movements(f)}
    node = n.getNode("C")
    assert not node.areFoes(mv["S2C->C2W"].link_index, mv["N2C->C2E"].link_index)
    assert node.areFoes(mv["S2C->C2W"].link_index, mv["N2C->C2S"].link_index)  # control


def _brute_force_span(path: nw.TurnPath, inside, half: float) -> tuple[float, float]:
    """Ego arclengths whose lane-wide cross-section touches the region ``inside(x, y)``."""
    hits = []
    for s in np.arange(path.stop_line_s, path.junction_exit_s, 0.01):
        x, y = path.point_at(s)
        h = path.heading_at(s)
        nx, ny = -math.sin(h), math.cos(h)
        if any(inside(x + u * nx, y + u * ny) for u in np.linspace(-half, half, 33)):
            hits.append(s)
    return min(hits), max(hits)


def test_crossing_zone_matches_a_brute_force_sweep(net) -> None:
    """The N2C straight internal lane :C_1_0 runs from (-1.6, 15.2) to (-1.6, -15.2) with
    width 3.2 m, i.e. it is the strip -3.2 <= x <= 0, -15.2 <= y <= 15.2 (stop lines 15.2 m from
    the centre, see test_left_turn_path_geometry); sweep the ego's cross-section along its
    path and compare the covered arclengths."""
    f = net("allway_stop")
    n = read_net(f)
    lane = n.getLane(":C_1_0")
    assert [q[:2] for q in lane.getShape()] == [(-1.6, 15.2), (-1.6, -15.2)]
    assert lane.getWidth() == pytest.approx(3.2)
    y_stop = 15.2  # [m] the N2C stop line's y, where the strip starts
    p = nw.turn_path(f, "S2C", "C2W")
    zone = next(z for z in nw.conflict_zones(f, p) if z.foe_paths[0].movement == "N2C->C2S")
    lo, hi = _brute_force_span(p, lambda x, y: -3.2 <= x <= 0.0 and -y_stop <= y <= y_stop, 1.6)
    # segment rectangles vs the curved footprint: agreement to a few cm
    assert zone.ego_s_entry == pytest.approx(lo, abs=0.1)
    assert zone.ego_s_exit == pytest.approx(hi, abs=0.15)
    # the foe's span along its own straight path is where its strip meets the ego footprint
    span = zone.foe_paths[0]
    stop = n.getLane("N2C_0").getLength()
    ys = [p.point_at(s)[1] for s in np.arange(lo, hi, 0.01)]
    assert stop <= span.s_entry <= stop + (y_stop - max(ys)) + 1.6 + 0.1
    assert span.s_exit >= stop + y_stop - min(ys) - 0.1


def test_no_zone_with_a_non_conflicting_right_turn(net) -> None:
    f = net("allway_stop")
    p = nw.turn_path(f, "S2C", "C2W")
    zones = nw.conflict_zones(f, p)
    # W2C -> C2S (right turn, adjacent lanes only touch) and own-approach followers
    assert not any(z.foe_paths[0].movement in ("W2C->C2S", "S2C->C2N") for z in zones)


def test_right_of_way_table(net) -> None:
    # priority junction: the major-road left turner W2C->C2N yields to oncoming E2C traffic
    f = net("priority")
    mv = {m.id: m for m in nw.movements(f)}
    ego = mv["W2C->C2N"].link_index
    assert nw.ego_must_yield(f, ego, mv["E2C->C2W"].link_index)
    assert not nw.ego_must_yield(f, mv["E2C->C2W"].link_index, ego)
    # two-way stop: the minor S2C yields to the major road
    f = net("twoway_stop")
    mv = {m.id: m for m in nw.movements(f)}
    ego = mv["S2C->C2W"].link_index
    assert nw.ego_must_yield(f, ego, mv["E2C->C2W"].link_index)
    assert nw.ego_must_yield(f, ego, mv["W2C->C2E"].link_index)


@pytest.mark.parametrize(
    ("build", "match"),
    [
        (lambda f: TrafficConfig(f, step_length=0.0), "step_length"),
        (lambda f: TrafficConfig(f, violator_probability=1.5), "violator_probability"),
        (
            lambda f: TrafficConfig(
                f, flows=(Flow(approach="N2C", movement="left", veh_per_hour=100, vtype="bus"),)
            ),
            "bus",
        ),
        (lambda f: TrafficConfig(f, fcd=True), "output_dir"),
        (lambda f: Flow(approach="N2C", movement="left", veh_per_hour=-1.0), "veh_per_hour"),
        (lambda f: Flow(approach="N2C", movement="uturn", veh_per_hour=1.0), "movement"),
        (lambda f: VType(decel=5.0, emergency_decel=4.0), "emergency_decel"),
        (lambda f: Ego(turn="back"), "turn"),
    ],
)
def test_config_rejects_bad_values(net, build, match) -> None:
    with pytest.raises(ValueError, match=match):
        build(net("allway_stop"))
