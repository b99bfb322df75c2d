"""TrafficSession with real libsumo: ego hand-off, foes' reactions, arbitration, collisions,
determinism and the session's life cycle."""

from __future__ import annotations

import math
from pathlib import Path

import libsumo
import numpy as np
import pytest

from drivermodel.traffic.config import Ego, Flow, TrafficConfig
from drivermodel.traffic.session import EGO_ID, TrafficSession


def _session(net_file: Path, **kw) -> TrafficSession:
    return TrafficSession(TrafficConfig(net_file=net_file, **kw), np.random.default_rng(7))


def _add_foe(vid: str, edges: list[str], depart_pos: float, speed: float = 13.9) -> None:
    libsumo.route.add(f"r_{vid}", edges)
    libsumo.vehicle.add(
        vid, f"r_{vid}", typeID="car", departPos=str(depart_pos), departSpeed=str(speed)
    )


def test_scripted_left_turn_follows_the_path_and_ends_on_the_exit_lane(net, scripted) -> None:
    with _session(net("allway_stop")) as ts:
        x0, y0, h0 = ts.ego_initial_pose()
        # S2C's stop line is at (1.6, -15.2) (lane centre 1.6 m right of the axis; the edge
        # ends 3.2 m cross-road width + 12 m corner radius from C); the bumper starts 0.1 m
        # (STOP_LINE_SETBACK) behind it
        assert (x0, y0, h0) == pytest.approx((1.6, -15.3, math.pi / 2))
        assert libsumo.vehicle.getLaneID(EGO_ID) == "S2C_0"
        assert libsumo.vehicle.getRoute(EGO_ID) == ("S2C", "C2W")
        ego = scripted(ts, speed=5.0)
        ego.going = True
        worst = 0.0
        lanes = [libsumo.vehicle.getLaneID(EGO_ID)]
        while not ts.hand_back():
            ego.tick()
            x, y = libsumo.vehicle.getPosition(EGO_ID)
            px, py = ts.ego_path.point_at(ego.s)
            worst = max(worst, math.hypot(x - px, y - py))
            lane = libsumo.vehicle.getLaneID(EGO_ID)
            if not lanes or lanes[-1] != lane:
                lanes.append(lane)
            assert ts.time < 20.0, "never aligned on the exit lane"
        # SUMO placed the ego's front bumper on the commanded path, through the internal lane
        assert worst < 0.01
        assert lanes == ["S2C_0", ":C_8_0", "C2W_0"]
        assert libsumo.vehicle.getRoadID(EGO_ID) == "C2W"
        assert libsumo.vehicle.getLaneID(EGO_ID) == "C2W_0"
        # handed back: SUMO drives it on along the exit lane
        s_handback = libsumo.vehicle.getLanePosition(EGO_ID)
        for _ in range(20):
            ego.tick()
        assert libsumo.vehicle.getLaneID(EGO_ID) == "C2W_0"
        assert libsumo.vehicle.getLanePosition(EGO_ID) > s_handback + 3.0
        with pytest.raises(RuntimeError):
            ts.move_ego(0.0, 0.0, 0.0, 0.0)
        assert ts.collisions() == []


def test_a_wide_swing_keeps_the_route_and_the_exact_position(net) -> None:
    """A turn swung 2.5 m wide (to the right, mid-junction) stays mapped on the turn's lanes."""
    with _session(net("allway_stop")) as ts:
        p = ts.ego_path
        s = ts.perceive().ego_s
        lanes = [ts.ego_lane]
        worst = 0.0
        while s < p.junction_exit_s + 10.0:
            s += 0.25
            x, y = p.point_at(s)
            h = p.heading_at(s)
            u = min(max((s - p.stop_line_s) / (p.junction_exit_s - p.stop_line_s), 0.0), 1.0)
            w = 2.5 * math.sin(u * math.pi)  # [m] to the right of the path
            x, y = x + w * math.sin(h), y - w * math.cos(h)
            ts.move_ego(float(x), float(y), h, 5.0)
            ts.step()
            assert ts.perceive().ego_s == pytest.approx(s, abs=0.5)
            worst = max(worst, math.dist(libsumo.vehicle.getPosition(EGO_ID), (x, y)))
            if lanes[-1] != ts.ego_lane:
                lanes.append(ts.ego_lane)
            assert libsumo.vehicle.getRoute(EGO_ID) == ("S2C", "C2W")
        assert lanes == ["S2C_0", ":C_8_0", "C2W_0"]
        assert worst < 1e-6
        assert ts.ego_offroad_time == 0.0


def _ego_in_zone(ts: TrafficSession, zone, ego_s: float) -> bool:
    return zone.ego_s_entry <= ego_s and ego_s - ts.config.ego.vtype.length <= zone.ego_s_exit


def test_foes_brake_and_nothing_passes_the_zone_while_the_ego_is_in_it(net, scripted) -> None:
    """Priority junction, major-road ego turns left and stalls in the oncoming lane's zone."""
    flows = (Flow(approach="E2C", movement="through", veh_per_hour=900.0),)
    with _session(net("priority"), flows=flows, ego=Ego(approach="W2C", turn="left")) as ts:
        zone = next(z for z in ts.conflict_zones if z.foe_paths[0].movement == "E2C->C2W")
        span = zone.foe_paths[0]
        ego = scripted(ts, speed=3.0)
        ego.stop_at = 0.5 * (zone.ego_s_entry + zone.ego_s_exit)
        in_zone_steps = 0
        min_speed_near = math.inf
        passed_while_in_zone = []
        crossed_after = set()
        while ts.time < 60.0:
            p = ts.perceive()
            if not ego.going and ts.time > 2.0:
                near = [o for o in p.conflicts if o.zone_id == zone.id and o.tta < 6.0]
                ego.going = not near  # enter only into a safe gap
            ego.tick()
            if ts.time > 40.0:
                ego.stop_at = None  # clear the junction for the last 20 s
            if _ego_in_zone(ts, zone, ego.s):
                in_zone_steps += 1
                for vid, (mv, s, _length, speed, _a) in ts.foe_path_states().items():
                    if mv != span.movement:
                        continue
                    if s >= span.s_entry:
                        passed_while_in_zone.append((ts.time, vid, s))
                    if span.s_entry - 30.0 <= s < span.s_entry:
                        min_speed_near = min(min_speed_near, speed)
            else:
                for vid, (mv, s, *_rest) in ts.foe_path_states().items():
                    if mv == span.movement and s > span.s_exit:
                        crossed_after.add((round(ts.time), vid))
        assert in_zone_steps * ts.config.step_length > 30.0
        assert passed_while_in_zone == []
        assert min_speed_near < 0.1  # the first foe braked to a stop before the zone
        assert ts.collisions() == []
        # and traffic resumed once the ego had left
        assert any(t > 40.0 for t, _vid in crossed_after)


def test_allway_foe_that_arrives_after_the_ego_waits_for_it(net, scripted) -> None:
    with _session(net("allway_stop"), courtesy_timeout=30.0) as ts:
        ego = scripted(ts, speed=5.0)
        ego.tick()
        assert ts.ego_arrival is not None
        _add_foe("late", ["E2C", "C2W"], depart_pos=150.0)
        release_s = max(
            z.ego_s_exit for z in ts.conflict_zones if z.foe_paths[0].movement == "E2C->C2W"
        )
        rows = []
        while ts.time < 12.0:
            ego.tick()
            rows.append(ts.perceive().ego_has_right_of_way)
        assert all(rows)  # the ego arrived first: it keeps the right of way
        assert ts.arrivals["late"] > ts.ego_arrival
        assert ts.held_foes == ("late",)
        assert libsumo.vehicle.getSpeed("late") < 0.1
        assert libsumo.vehicle.getLaneID("late") == "E2C_0"  # waiting at its stop line
        ego.going = True
        while ego.s - ts.config.ego.vtype.length <= release_s:
            ego.tick()
            assert libsumo.vehicle.getLaneID("late") == "E2C_0"
            assert libsumo.vehicle.getSpeed("late") < 0.1
        for _ in range(200):
            ego.tick()
        # released: it has crossed the junction after the ego
        assert libsumo.vehicle.getRoadID("late") == "C2W"
        assert ts.collisions() == []


def test_allway_foe_that_arrived_first_goes_first(net, scripted) -> None:
    """Foes arrive before the ego (inserted at 20 s) and, with a 10 s jmAllwayStopWait, still
    stand at their stop line when it arrives: they go first and are never held."""
    flows = (Flow(approach="E2C", movement="through", veh_per_hour=1800.0, begin=0.0, end=8.0),)
    cfg = dict(flows=flows, ego=Ego(insert_time=20.0), allway_stop_wait=10.0, courtesy_timeout=1e3)
    with _session(net("allway_stop"), **cfg) as ts:
        ego = scripted(ts, speed=5.0)
        ego.tick()
        first = [v for v, t in ts.arrivals.items() if t < ts.ego_arrival]
        assert first, "precondition: a foe stands at its stop line before the ego arrives"
        rows = []
        roads: dict[str, set[str]] = {v: set() for v in first}
        while ts.time < 60.0:
            ego.tick()
            rows.append((ts.time, ts.perceive().ego_has_right_of_way))
            assert not set(first) & set(ts.held_foes)
            for v in first:
                if v in libsumo.vehicle.getIDList():
                    roads[v].add(libsumo.vehicle.getRoadID(v))
        # no right of way while the first foe waits its 10 s; it then crosses
        assert not any(row for t, row in rows if t < ts.arrivals[first[0]] + 10.0)
        assert all("C2W" in r for r in roads.values())
        # once the foes ahead have cleared the ego has the right of way; later ones are held
        assert rows[-1][1] and ts.held_foes


def test_courtesy_timeout_lets_a_held_foe_go_when_the_ego_hesitates(net, scripted) -> None:
    with _session(net("allway_stop"), courtesy_timeout=3.0) as ts:
        ego = scripted(ts, speed=5.0)  # never goes
        # 22.8 m before its stop line (E2C_0 is 184.8 m long), as with the former 7.2 m
        # junction: far enough back to stop at the line from 13.9 m/s with its 4.5 m/s^2
        # (13.9^2 / (2 * 4.5) = 21.5 m), so SUMO can insert it in front of the all-way stop
        _add_foe("late", ["E2C", "C2W"], depart_pos=162.0)
        held_at = None
        roads = set()
        while ts.time < 30.0:
            ego.tick()
            if held_at is None and ts.held_foes:
                held_at = ts.time
            if "late" in libsumo.vehicle.getIDList():
                roads.add(libsumo.vehicle.getRoadID("late"))
        assert held_at is not None
        assert ts.ego_arrival == pytest.approx(held_at + 3.0, abs=2 * ts.config.step_length)
        assert "C2W" in roads


def test_forced_go_into_an_unsafe_gap_is_a_recorded_collision(net, tmp_path: Path) -> None:
    with _session(net("priority"), ego=Ego(approach="W2C", turn="left"), output_dir=tmp_path) as ts:
        _add_foe("fast", ["E2C", "C2W"], depart_pos=179.0)
        ts.step()
        assert not ts.perceive().ego_has_right_of_way  # oncoming car 1.4 s away
        s = ts.perceive().ego_s
        for _ in range(100):
            s += 6.0 * ts.config.step_length
            x, y = ts.ego_path.point_at(s)
            ts.move_ego(float(x), float(y), ts.ego_path.heading_at(s), 6.0)
            ts.step()
        hits = [c for c in ts.collisions() if c.involves_ego]
        assert len(hits) == 1
        assert {hits[0].collider, hits[0].victim} == {"fast", EGO_ID}
        assert hits[0].lane.startswith(":C_")
    text = (tmp_path / "collisions.xml").read_text()
    assert 'collider="fast"' in text and 'victim="ego"' in text
    # SUMO's SSM device ran on the moved ego and logged the conflict with the foe
    assert "<conflict begin=" in (tmp_path / "ssm.xml").read_text()
    assert 'foe="fast"' in (tmp_path / "ssm.xml").read_text()


def _foe_trajectories(net_file: Path, seed: int) -> list[tuple]:
    flows = (
        Flow(approach="E2C", movement="through", veh_per_hour=500.0),
        Flow(approach="N2C", movement="left", veh_per_hour=300.0),
        Flow(approach="W2C", movement="through", veh_per_hour=400.0),
    )
    cfg = TrafficConfig(net_file=net_file, flows=flows, seed=seed, violator_probability=0.3)
    rows = []
    with TrafficSession(cfg, np.random.default_rng(seed)) as ts:
        x, y, h = ts.ego_initial_pose()
        for k in range(600):
            ts.move_ego(x, y, h, 0.0)
            ts.step()
            if k % 10 == 0:
                rows.append((ts.time, tuple(ts.foes()), ts.perceive()))
    return rows


def test_same_seed_same_foe_trajectories(net) -> None:
    a = _foe_trajectories(net("allway_stop"), seed=3)
    b = _foe_trajectories(net("allway_stop"), seed=3)
    c = _foe_trajectories(net("allway_stop"), seed=4)
    assert sum(len(r[1]) for r in a) > 100  # there is traffic
    assert a == b
    assert a != c


def test_lifecycle_close_idempotent_context_manager_and_single_session(net) -> None:
    f = net("allway_stop")
    ts = _session(f)
    ts.start()
    other = _session(f)
    with pytest.raises(RuntimeError, match="one simulation per process"):
        other.start()
    ts.close()
    ts.close()  # idempotent
    with pytest.raises(RuntimeError, match="not running"):
        ts.step()
    with pytest.raises(RuntimeError, match="starts once"):
        ts.start()
    with other:  # the slot is free again
        assert EGO_ID in libsumo.vehicle.getIDList()
    other.close()
    with _session(f) as third:
        third.step()
    assert not Path(third._tmp).exists()  # temporary route file removed


def test_bad_ego_movement_is_rejected_before_sumo_starts(net) -> None:
    with pytest.raises(ValueError, match="no|not in"):
        _session(net("allway_stop"), ego=Ego(approach="C2S", turn="left"))


def _row_after(ts: TrafficSession, steps: int) -> bool:
    x, y, h = ts.ego_initial_pose()
    for _ in range(steps):
        ts.move_ego(x, y, h, 0.0)
        ts.step()
    return ts.perceive().ego_has_right_of_way


def test_twoway_stop_minor_ego_yields_to_the_major_road(net) -> None:
    with _session(net("twoway_stop")) as ts:  # ego S2C (minor, stop sign), left turn
        assert _row_after(ts, 2)  # stopped at its line, nobody near
        _add_foe("far", ["E2C", "C2W"], depart_pos=0.0)  # ~13 s away on the major road
        assert _row_after(ts, 2)
        while "far" in libsumo.vehicle.getIDList():
            first = next(o for o in ts.perceive().conflicts if o.foe_id == "far")
            if first.inside or first.tta <= ts.config.priority_horizon:
                break
            _row_after(ts, 1)
        assert not _row_after(ts, 1)  # within the horizon: the ego must yield
        for _ in range(400):
            _row_after(ts, 1)
        assert "far" not in libsumo.vehicle.getIDList() or libsumo.vehicle.getRoadID("far") == "C2W"
        assert _row_after(ts, 1)


def test_priority_major_left_turner_yields_to_oncoming_not_to_minor(net) -> None:
    with _session(net("priority"), ego=Ego(approach="W2C", turn="left")) as ts:
        assert _row_after(ts, 2)
        _add_foe("minor", ["S2C", "C2N"], depart_pos=150.0)  # minor road: yields to the ego
        assert _row_after(ts, 20)
        assert any(o.foe_id == "minor" for o in ts.perceive().conflicts)
        _add_foe("oncoming", ["E2C", "C2W"], depart_pos=150.0)
        assert not _row_after(ts, 2)


def test_fcd_output_on_request(net, tmp_path: Path) -> None:
    with _session(net("allway_stop"), output_dir=tmp_path, fcd=True, ssm=False) as ts:
        _row_after(ts, 10)
    text = (tmp_path / "fcd.xml").read_text()
    assert '<vehicle id="ego"' in text
    assert not (tmp_path / "ssm.xml").exists()


@pytest.mark.parametrize("p_violate", [0.0, 1.0])
def test_violators_roll_through_the_stop(net, p_violate: float) -> None:
    rng = np.random.default_rng(11)
    state = rng.bit_generator.state
    cfg = TrafficConfig(net_file=net("allway_stop"), violator_probability=p_violate)
    with TrafficSession(cfg, rng) as ts:
        _add_foe("f", ["E2C", "C2W"], depart_pos=100.0)
        min_speed = math.inf
        x, y, h = ts.ego_initial_pose()
        ts.step()
        while ts.time < 20.0 and "f" in libsumo.vehicle.getIDList():
            ts.move_ego(x, y, h, 0.0)
            ts.step()
            if libsumo.vehicle.getLaneID("f") == "E2C_0":
                min_speed = min(min_speed, libsumo.vehicle.getSpeed("f"))
        assert math.isfinite(min_speed)
        if p_violate == 1.0:
            assert min_speed > 5.0 and "f" not in ts.arrivals  # never stopped, never held
        else:
            assert min_speed < 0.1 and "f" in ts.arrivals
    assert rng.bit_generator.state == state  # the caller's stream is untouched


def test_foe_states_match_sumo(net) -> None:
    """Positions from the lane geometry and accelerations from speed differences agree with
    SUMO's own values, also on the curved internal lanes."""
    flows = (
        Flow(approach="E2C", movement="left", veh_per_hour=600.0),
        Flow(approach="N2C", movement="through", veh_per_hour=600.0),
    )
    with _session(net("allway_stop"), flows=flows) as ts:
        x0, y0, h0 = ts.ego_initial_pose()
        checked = 0
        for _ in range(800):
            ts.move_ego(x0, y0, h0, 0.0)
            ts.step()
            for f in ts.foes():
                fx, fy = libsumo.vehicle.getPosition(f.id)
                h = math.radians(90.0 - libsumo.vehicle.getAngle(f.id))
                cx, cy = fx - 0.5 * f.length * math.cos(h), fy - 0.5 * f.length * math.sin(h)
                assert math.hypot(f.x - cx, f.y - cy) < 1e-3
                assert abs((f.heading - h + math.pi) % (2 * math.pi) - math.pi) < 1e-3
                assert f.speed == pytest.approx(libsumo.vehicle.getSpeed(f.id))
                if libsumo.vehicle.getLanePosition(f.id) > 10.0:  # not just inserted
                    assert f.accel == pytest.approx(libsumo.vehicle.getAcceleration(f.id), abs=1e-6)
                checked += 1
        assert checked > 1000


@pytest.mark.parametrize("variant", ["allway_stop", "twoway_stop", "priority"])
@pytest.mark.parametrize(("approach", "turn", "exit_lane"), [
    ("S2C", "left", "C2W_0"), ("S2C", "through", "C2N_0"), ("S2C", "right", "C2E_0"),
    ("W2C", "left", "C2N_0"),
])  # fmt: skip
def test_every_turn_hands_back_on_its_exit_lane(net, scripted, variant, approach, turn, exit_lane):
    with _session(net(variant), ego=Ego(approach=approach, turn=turn)) as ts:
        ego = scripted(ts, speed=6.0)
        ego.going = True
        while not ts.hand_back():
            ego.tick()
            assert ts.time < 15.0
        assert libsumo.vehicle.getLaneID(EGO_ID) == exit_lane
        assert ts.ego_offroad_time == 0.0


def test_sumo_alone_reference_runs_and_respects_the_open_session(net) -> None:
    from drivermodel.traffic.reference import sumo_alone_wall_time

    cfg = TrafficConfig(
        net_file=net("allway_stop"),
        flows=(Flow(approach="E2C", movement="through", veh_per_hour=600.0),),
    )
    assert sumo_alone_wall_time(cfg, duration=5.0) > 0.0
    with TrafficSession(cfg, np.random.default_rng(0)):
        with pytest.raises(RuntimeError, match="close it"):
            sumo_alone_wall_time(cfg, duration=1.0)


def test_minor_road_foe_yields_to_the_major_road_ego(net) -> None:
    """The minor-road through foe S2C->C2N merges with the major-road ego's left turn
    W2C->C2N into C2N. Yielding at a merge means: the foe does not enter the shared area
    before the ego, and while both are in it, it stays behind the ego's rear by at least its
    standstill gap. (The merge zone runs 11.7 m along the ego's path to the junction exit,
    longer than a following gap, so a yielding foe following the ego is in the zone's upstream
    end while the ego's rear is still in its downstream end.)"""
    with _session(net("priority"), ego=Ego(approach="W2C", turn="left")) as ts:
        # 34.8 m (184.8 - 150, 2.5 s at 13.9 m/s) from its stop line, 3.8 s from the zone:
        # unbraked it would be in the zone with the ego (which occupies it from 3.1 s to 6.4 s)
        _add_foe("minor", ["S2C", "C2N"], depart_pos=150.0)
        ts.step()
        zone = next(z for z in ts.conflict_zones if z.foe_paths[0].movement == "S2C->C2N")
        span = zone.foe_paths[0]
        foe_exit = ts.movement_paths["S2C->C2N"].junction_exit_s
        # a merge: both spans end where both paths end, at C2N's start (1.6, 15.2)
        assert zone.ego_s_exit == pytest.approx(ts.ego_path.junction_exit_s)
        assert span.s_exit == pytest.approx(foe_exit)
        np.testing.assert_allclose(ts.ego_path.point_at(zone.ego_s_exit), [1.6, 15.2], atol=1e-9)
        ego_len = ts.config.ego.vtype.length  # [m]
        min_gap = ts.config.vtypes["car"].min_gap  # [m] standstill
        s = ts.perceive().ego_s
        min_speed = math.inf
        ego_entered = False
        both_in_zone_steps = 0
        for _ in range(200):
            s += 5.0 * ts.config.step_length
            x, y = ts.ego_path.point_at(s, ends="clamp")
            ts.move_ego(x, y, ts.ego_path.heading_at(s), 5.0)
            ts.step()
            ego_entered = ego_entered or s >= zone.ego_s_entry
            state = ts.foe_path_states().get("minor")
            if state is None:
                continue
            min_speed = min(min_speed, state[3])
            foe_in_zone = state[1] >= span.s_entry
            assert not (foe_in_zone and not ego_entered)  # the ego goes first
            ego_in_zone = zone.ego_s_entry <= s and s - ego_len <= zone.ego_s_exit
            if foe_in_zone and ego_in_zone:
                both_in_zone_steps += 1
                # bumper gap along the merge: distances to the common end point
                gap = (span.s_exit - state[1]) - (zone.ego_s_exit - (s - ego_len))
                assert gap >= min_gap
        assert min_speed < 8.0  # it slowed down for the ego
        assert both_in_zone_steps > 0  # it follows the ego into the merge, so the gap was checked
        assert ts.collisions() == []
