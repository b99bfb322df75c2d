"""Metrics on hand-made trajectories with closed-form answers (PET, TTC, DRAC, swing width...)."""

from __future__ import annotations

import math

import numpy as np
import pandas as pd
import pytest

from drivermodel.metrics import MetricParams, compute_run_metrics, conflict_table, foe_conflicts
from drivermodel.metrics.footprint import (
    convex_overlap,
    distance_to_polyline,
    points_in_polygon,
    rect_corners,
    rects_hit_polygon,
)

DT = 0.05  # [s] traffic step of the hand-made runs
EGO_L, EGO_W = 4.0, 2.0  # [m]
ZONE = [[-2.0, -2.0], [2.0, -2.0], [2.0, 2.0], [-2.0, 2.0]]  # the conflict zone, a 4 m square


def make_ts(t, x, y, psi, speed, *, phase="turning", **cols) -> pd.DataFrame:
    """A run time series with the contract's columns; x, y are the footprint centre here."""
    n = len(t)
    psi = np.broadcast_to(np.asarray(psi, float), (n,))
    cg_back = 0.0  # the CG is at the centre in these runs
    df = pd.DataFrame(
        {
            "t": t,
            "phase": np.broadcast_to(np.asarray(phase), (n,)),
            "x": x - cg_back * np.cos(psi),
            "y": y - cg_back * np.sin(psi),
            "psi": psi,
            "front_x": x + 0.5 * EGO_L * np.cos(psi),
            "front_y": y + 0.5 * EGO_L * np.sin(psi),
            "speed": np.broadcast_to(np.asarray(speed, float), (n,)),
            "accel": 0.0,
            "lat_acc": 0.0,
            "wheel_angle": 0.0,
            "wheel_rate": 0.0,
            "path_s": 0.0,
            "lateral_offset": 0.0,
            "gap_foe": "",
            "gap_tta": np.inf,
            "gap_distance": np.inf,
            "right_of_way": True,
            "go": True,
        }
    )
    for k, v in cols.items():
        df[k] = v
    return df


def make_foe(t, x, y, psi, speed, accel=0.0, fid="f1", length=4.0, width=2.0) -> pd.DataFrame:
    n = len(t)
    return pd.DataFrame(
        {
            "t": t,
            "id": fid,
            "x": np.broadcast_to(np.asarray(x, float), (n,)),
            "y": np.broadcast_to(np.asarray(y, float), (n,)),
            "psi": psi,
            "speed": np.broadcast_to(np.asarray(speed, float), (n,)),
            "accel": np.broadcast_to(np.asarray(accel, float), (n,)),
            "length": length,
            "width": width,
        }
    )


def crossing(t_end: float, foe_x0: float):
    """Ego northbound at 5 m/s through the zone from y = -20, foe eastbound at 10 m/s at y = 0."""
    t = np.round(np.arange(0.0, t_end + DT / 2, DT), 10)
    ts = make_ts(t, np.zeros_like(t), -20.0 + 5.0 * t, math.pi / 2, 5.0)
    foes = make_foe(t, foe_x0 + 10.0 * t, 0.0, 0.0, 10.0)
    geometry = {"conflict_zones": [{"id": "z1", "polygon": ZONE}]}
    return ts, foes, geometry


# --- footprint geometry ------------------------------------------------------------------


def test_rect_corners_and_overlap():
    c = rect_corners(1.0, 2.0, math.pi / 2, 4.0, 2.0)
    # heading north: length along y, width along x
    np.testing.assert_allclose(c.min(0), [0.0, 0.0], atol=1e-12)
    np.testing.assert_allclose(c.max(0), [2.0, 4.0], atol=1e-12)
    a = rect_corners(0.0, 0.0, 0.0, 4.0, 2.0)
    # a 45-degree rotated square reaches sqrt(2) from its centre: apart at 2 + sqrt(2) + eps
    b_touch = rect_corners(2.0 + math.sqrt(2) - 1e-6, 0.0, math.pi / 4, 2.0, 2.0)
    b_apart = rect_corners(2.0 + math.sqrt(2) + 1e-6, 0.0, math.pi / 4, 2.0, 2.0)
    assert convex_overlap(a, b_touch)
    assert not convex_overlap(a, b_apart)


def test_polygon_hits_including_nonconvex():
    # an L-shaped zone: the notch at x > 1, y > 1 is outside
    ell = np.array([[0, 0], [3, 0], [3, 1], [1, 1], [1, 3], [0, 3]], float)
    assert points_in_polygon(np.array([[0.5, 2.5], [2.5, 0.5], [2.0, 2.0]]), ell).tolist() == [
        True,
        True,
        False,
    ]
    small = rect_corners(np.array([2.0, 2.0, 2.5]), np.array([2.0, 0.5, 2.5]), 0.0, 0.4, 0.4)
    assert rects_hit_polygon(small, ell).tolist() == [False, True, False]
    # a long thin bar crossing the notch's arm with no corner inside and no vertex inside it
    bar = rect_corners(0.5, 2.0, 0.0, 10.0, 0.2)[None]
    assert rects_hit_polygon(bar, ell).tolist() == [True]


def test_distance_to_polyline_clamps_the_ends():
    line = [[0.0, 0.0], [10.0, 0.0], [10.0, 10.0]]
    pts = np.array([[5.0, 1.0], [5.0, -2.0], [11.0, 5.0], [-3.0, 4.0]])
    np.testing.assert_allclose(distance_to_polyline(pts, line), [1.0, 2.0, 1.0, 5.0])


# --- PET -----------------------------------------------------------------------------------


def test_pet_foe_after_ego():
    # ego footprint in the zone while its centre y is in [-4, 4]: t in [3.2, 4.8]
    # foe from x0 = -60: in the zone while x in [-4, 4]: t in [5.6, 6.4] -> PET = 0.8 s
    ts, foes, geometry = crossing(8.0, -60.0)
    m = compute_run_metrics(ts, foes, geometry, EGO_L, EGO_W)
    assert m["pet_z1"] == pytest.approx(0.8, abs=2e-4)
    # min_pet is the conflict events' (metrics.encounters): their area is the swept footprints'
    # overlap, the 2 m square |x|, |y| <= 1; the ego leaves it at 4.6 s, the foe enters it at
    # 5.7 s -> PET 1.1 s
    assert m["min_pet"] == pytest.approx(1.1, abs=2e-4)
    assert m["min_pet_crossing"] == m["min_pet"] and m["n_conflicts_crossing"] == 1
    assert m["ego_entered_z1"]
    assert not m["collision_footprint"]
    assert m["min_ttc"] == math.inf  # constant velocities that never meet
    assert m["went_into_conflict"]  # 1.1 s < pet_critical


def test_pet_foe_before_ego():
    # foe from x0 = -30: in the zone for t in [2.6, 3.4]; ego enters at 3.2 -> overlap, PET 0
    ts, foes, geometry = crossing(8.0, -30.0)
    assert compute_run_metrics(ts, foes, geometry, EGO_L, EGO_W)["pet_z1"] == 0.0
    # foe from x0 = -20: zone for t in [1.6, 2.4]; ego enters at 3.2 -> PET = 0.8 s
    ts, foes, geometry = crossing(8.0, -20.0)
    assert compute_run_metrics(ts, foes, geometry, EGO_L, EGO_W)["pet_z1"] == pytest.approx(
        0.8, abs=2e-4
    )


# --- TTC, DRAC, collision ------------------------------------------------------------------


def test_ttc_crossing_constant_velocity():
    # foe from x0 = -40: overlap needs |x_f + 10 tau| <= 3 and |y_e + 5 tau| <= 3, so
    # TTC(t) = max(3.7 - t, 3.4 - t) = 3.7 - t; the record stops at t = 1 before any contact
    ts, foes, geometry = crossing(1.0, -40.0)
    _, _, conflicts = foe_conflicts(ts, foes, geometry, EGO_L, EGO_W)
    (c,) = conflicts
    assert c.min_ttc == pytest.approx(2.7, abs=2e-4)
    assert c.t_min_ttc == pytest.approx(1.0)
    # DRAC = (v_foe - v_ego . h_foe) / (2 TTC) = 10 / (2 * 2.7) at t = 1
    assert c.max_drac == pytest.approx(10.0 / (2 * 2.7), rel=1e-3)
    assert not c.collision


def test_ttc_and_drac_of_a_foe_braking_behind_a_stopped_ego():
    # ego stands across the foe's lane (centre at the origin, heading north, x in [-1, 1]);
    # the foe (centre x_f, front at x_f + 2) brakes at a from 10 m/s to stop 1 m short
    v0, x0, gap = 10.0, -30.0, 1.0
    a = v0**2 / (2 * ((-1.0 - gap) - (x0 + 2.0)))  # [m/s^2]
    t = np.round(np.arange(0.0, v0 / a, DT), 10)
    vf = v0 - a * t
    xf = x0 + v0 * t - 0.5 * a * t**2
    ts = make_ts(t, np.zeros_like(t), np.zeros_like(t), math.pi / 2, 0.0)
    foes = make_foe(t, xf, 0.0, 0.0, vf, accel=-a)
    m = compute_run_metrics(ts, foes, {}, EGO_L, EGO_W)
    # TTC(t) = (-1 - (x_f + 2)) / v_f = v_f / (2a) + gap / v_f, minimal at v_f = sqrt(2 a gap)
    ttc = (-3.0 - xf) / vf
    assert m["min_ttc"] == pytest.approx(ttc.min(), abs=1e-3)
    assert ttc.min() == pytest.approx(2 * math.sqrt(gap / (2 * a)), abs=1e-3)
    # DRAC = v_f / (2 TTC) = a v_f^2 / (v_f^2 + 2 a gap), largest at t = 0
    assert m["max_drac"] == pytest.approx(a * v0**2 / (v0**2 + 2 * a * gap), rel=1e-3)
    assert not m["collision_footprint"]
    # hard braking at a ~ 1.92 m/s^2 is not hard; with a 1.5 m/s^2 threshold it is one episode
    assert m["foe_hard_brakes"] == 0
    p = MetricParams(hard_brake=1.5)
    assert compute_run_metrics(ts, foes, {}, EGO_L, EGO_W, p)["foe_hard_brakes"] == 1
    assert m["foe_min_accel"] == pytest.approx(-a)


def test_footprint_collision():
    # the same foe without braking hits the ego's side when its front reaches x = -1: t = 2.7
    t = np.round(np.arange(0.0, 4.0, DT), 10)
    ts = make_ts(t, np.zeros_like(t), np.zeros_like(t), math.pi / 2, 0.0)
    foes = make_foe(t, -30.0 + 10.0 * t, 0.0, 0.0, 10.0)
    m = compute_run_metrics(ts, foes, {}, EGO_L, EGO_W)
    assert m["collision_footprint"]
    assert 2.7 - 1e-9 <= m["t_collision_footprint"] <= 2.7 + DT
    assert m["min_ttc"] == 0.0
    table = conflict_table(foe_conflicts(ts, foes, {}, EGO_L, EGO_W)[2])
    assert table.loc[0, "foe"] == "f1" and bool(table.loc[0, "collision"])


# --- decision ------------------------------------------------------------------------------


def decision_run(go_at: float | None, tta_at_go: float = 5.2) -> pd.DataFrame:
    t = np.round(np.arange(0.0, 12.0, DT), 10)
    gap_foe = np.where(t < 2.0, "f1", np.where(t < 2.5, "", np.where(t < 4.0, "f2", "f3")))
    go = np.zeros(len(t), bool) if go_at is None else t >= go_at - 1e-9
    turning_from = None if go_at is None else go_at + 0.5
    phase = np.full(len(t), "waiting", dtype=object)
    if turning_from is not None:
        phase = np.where(t >= turning_from - 1e-9, "turning", "waiting")
        phase = np.where(t >= turning_from + 4.0 - 1e-9, "exited", phase)
    s = np.where(phase == "waiting", 10.0, 10.0 + 5.0 * (t - (turning_from or 0.0)))
    ts = make_ts(
        t,
        np.zeros_like(t),
        np.zeros_like(t),
        math.pi / 2,
        0.0,
        phase=phase,
        gap_foe=gap_foe,
        gap_tta=np.where(gap_foe == "f3", tta_at_go, 3.0),
        gap_distance=np.where(gap_foe == "f3", 60.0, 30.0),
        go=go,
        path_s=s,
    )
    return ts


def test_decision_metrics_known_answers():
    # a major-road left turn: HCM 2010 Exh. 19-10 critical gap 4.1 s
    geometry = {"stop_line_s": 10.0, "junction_exit_s": 25.0, "movement": "left_from_major"}
    m = compute_run_metrics(decision_run(4.5), pd.DataFrame(), geometry, EGO_L, EGO_W)
    assert m["went"] and not m["stall"]
    # f3 became the gap at t = 4.0 and was taken at 4.5; the ego stopped at the line at t = 0
    assert m["decision_time"] == pytest.approx(0.5)
    assert m["wait_time"] == pytest.approx(4.5)
    assert m["rejected_gaps"] == 2  # f1 and f2 passed; f3 was accepted
    assert m["accepted_gap_tta"] == pytest.approx(5.2)
    assert m["accepted_gap_distance"] == pytest.approx(60.0)
    assert not m["went_while_unsafe"]
    # 15 m from the stop line to the junction exit at 5 m/s
    assert m["turn_duration"] == pytest.approx(3.0, abs=1e-9)
    unsafe = compute_run_metrics(decision_run(4.5, 3.5), pd.DataFrame(), geometry, EGO_L, EGO_W)
    assert unsafe["went_while_unsafe"]
    # the same short gap is no danger if its road user brakes to stop before the zone: 60 m
    # away at 10 m/s braking at 1 m/s^2 stops after 50 m; at 0.5 m/s^2 it needs 100 m
    t = np.round(np.arange(0.0, 12.0, DT), 10)
    for accel, yielding in ((-1.0, True), (-0.5, False), (0.0, False)):
        foe = make_foe(t, 100.0, 100.0, 0.0, 10.0, accel=accel, fid="f3")
        m = compute_run_metrics(decision_run(4.5, 3.5), foe, geometry, EGO_L, EGO_W)
        assert m["accepted_gap_yielding"] is yielding
        assert m["went_while_unsafe"] is not yielding


def test_stall():
    geometry = {"stop_line_s": 10.0}
    m = compute_run_metrics(decision_run(None), pd.DataFrame(), geometry, EGO_L, EGO_W)
    assert not m["went"] and m["stall"]
    assert math.isnan(m["decision_time"])
    assert m["rejected_gaps"] == 2  # f1, f2 passed; f3 is still the current gap at the end
    assert math.isnan(m["wait_time"])
    late = compute_run_metrics(
        decision_run(4.5), pd.DataFrame(), geometry, EGO_L, EGO_W, MetricParams(stall_window=4.0)
    )
    assert late["went"] and late["stall"]


# --- manoeuvre -----------------------------------------------------------------------------


def quarter_turn(delta, n=400):
    """A left turn on a circle of radius 10 m about (0, 10); the ego at radius 10 + delta(th)."""
    th = np.linspace(0.0, math.pi / 2, n)
    ref = np.c_[10.0 * np.sin(th), 10.0 - 10.0 * np.cos(th)]  # from (0,0) heading +x, turning left
    r = 10.0 + delta(th)
    t = np.linspace(0.0, 5.0, n)
    ts = make_ts(t, r * np.sin(th), 10.0 - r * np.cos(th), th, 5.0)
    return ts, {"reference_path": ref.tolist()}


def test_swing_width_outward_and_inward():
    ts, geometry = quarter_turn(lambda th: 0.7 * np.sin(2 * th))
    m = compute_run_metrics(ts, pd.DataFrame(), geometry, EGO_L, EGO_W)
    # outside the circle of a left turn = right of the path = negative offset
    assert m["swing_out"] == pytest.approx(0.7, abs=2e-3)
    assert m["swing_width"] == pytest.approx(0.7, abs=2e-3)
    assert m["swing_in"] == pytest.approx(0.0, abs=2e-3)
    ts, geometry = quarter_turn(lambda th: -0.4 * np.sin(2 * th))
    m = compute_run_metrics(ts, pd.DataFrame(), geometry, EGO_L, EGO_W)
    assert m["swing_in"] == pytest.approx(0.4, abs=2e-3)
    assert m["swing_out"] == pytest.approx(0.0, abs=2e-3)


def test_encroachment_and_offroad():
    t = np.round(np.arange(0.0, 2.0, DT), 10)
    lanes = {"own": [[-50.0, 0.0], [50.0, 0.0]], "opp": [[50.0, 3.2], [-50.0, 3.2]]}
    geometry = {"lanes": lanes, "opposing_lanes": ["opp"], "lane_widths": {"own": 3.2, "opp": 3.2}}
    # centre at y = 1: the left corners at y = 2, 0.4 m into the opposing lane (y >= 1.6)
    ts = make_ts(t, 5.0 * t, 1.0, 0.0, 5.0)
    m = compute_run_metrics(ts, pd.DataFrame(), geometry, EGO_L, EGO_W)
    assert m["opposing_encroachment"] == pytest.approx(0.4, abs=1e-9)
    assert m["opposing_time"] == pytest.approx(len(t) * DT)
    assert m["offroad_distance"] == 0.0
    # centre at y = -1: the right corners at y = -2, 0.4 m beyond the road edge at y = -1.6
    ts = make_ts(t, 5.0 * t, -1.0, 0.0, 5.0)
    m = compute_run_metrics(ts, pd.DataFrame(), geometry, EGO_L, EGO_W)
    assert m["offroad_distance"] == pytest.approx(0.4, abs=1e-9)
    assert m["opposing_encroachment"] == 0.0
    # a junction polygon covering the ego puts it back on the road
    geometry["junction_polygon"] = [[-10, -10], [20, -10], [20, 10], [-10, 10]]
    m = compute_run_metrics(ts, pd.DataFrame(), geometry, EGO_L, EGO_W)
    assert m["offroad_distance"] == 0.0


def test_peaks_and_muscle_effort():
    T = 4.0
    t = np.linspace(0.0, T, 801)
    lat = 2.0 * np.sin(math.pi * t / T)  # [m/s^2], peak jerk 2 pi / T at t = 0
    ts = make_ts(
        t,
        np.zeros_like(t),
        np.zeros_like(t),
        0.0,
        1.0,
        lat_acc=lat,
        wheel_rate=-3.0 * np.sin(t),
        act_a=0.5,
        act_b=t / T,
    )
    m = compute_run_metrics(ts, pd.DataFrame(), {}, EGO_L, EGO_W)
    assert m["peak_lat_acc"] == pytest.approx(2.0, abs=1e-6)
    assert m["peak_lat_jerk"] == pytest.approx(2.0 * math.pi / T, rel=1e-3)
    assert m["peak_wheel_rate"] == pytest.approx(3.0, abs=1e-4)
    # integral of 0.25 + (t/T)^2 over [0, T] = T/4 + T/3
    assert m["muscle_effort"] == pytest.approx(T / 4 + T / 3, rel=1e-5)
    assert m["peak_activation"] == pytest.approx(1.0)
    assert m["time_saturated"] == pytest.approx(0.05 * T, abs=2 * T / 800)


def test_no_muscles_gives_nan():
    ts, foes, geometry = crossing(2.0, -60.0)
    m = compute_run_metrics(ts, foes, geometry, EGO_L, EGO_W)
    assert math.isnan(m["muscle_effort"]) and math.isnan(m["swing_width"])
    assert all(isinstance(v, (float, int, bool)) for v in m.values())


def test_road_geometry_of_the_demo_network():
    from _support import REPO
    from drivermodel.metrics.road import road_geometry

    net = REPO / "sumo_net" / "allway_stop" / "intersection.net.xml"
    road = road_geometry(net, "S2C", "C2W")
    # a left turn from the south into the west arm: oncoming lanes are W2C and C2S
    assert road["opposing_lanes"] == ["C2S_0", "W2C_0"]
    assert road["lane_widths"]["S2C_0"] > 2.5
    poly = np.asarray(road["junction_polygon"])
    assert points_in_polygon(np.array([[0.0, 0.0], [50.0, 0.0]]), poly).tolist() == [True, False]


def test_ttc_search_matches_brute_force_on_random_encounters():
    """The circle-bounded, bisected TTC equals a brute-force 2 ms scan of tau."""
    from drivermodel.metrics.conflict import _ttc_series
    from drivermodel.metrics.tracks import Track

    rng = np.random.default_rng(7)
    n = 120
    t = np.arange(n, dtype=float)  # one independent encounter per "sample"

    def track(name, length, width):
        return Track(
            id=name,
            t=t,
            cx=rng.uniform(-20, 20, n),
            cy=rng.uniform(-20, 20, n),
            psi=rng.uniform(-math.pi, math.pi, n),
            speed=rng.uniform(0, 15, n),
            length=length,
            width=width,
        )

    ego, foe = track("ego", 4.5, 1.8), track("f", 5.0, 2.0)
    p = MetricParams()
    ttc, _, current = _ttc_series(ego, foe, t, np.ones(n, bool), p)
    taus = np.arange(0.0, p.ttc_horizon, 2e-3)
    finite = 0
    for i in range(n):
        a = rect_corners(
            ego.cx[i] + ego.speed[i] * np.cos(ego.psi[i]) * taus,
            ego.cy[i] + ego.speed[i] * np.sin(ego.psi[i]) * taus,
            ego.psi[i], ego.length, ego.width,
        )  # fmt: skip
        b = rect_corners(
            foe.cx[i] + foe.speed[i] * np.cos(foe.psi[i]) * taus,
            foe.cy[i] + foe.speed[i] * np.sin(foe.psi[i]) * taus,
            foe.psi[i], foe.length, foe.width,
        )  # fmt: skip
        hits = convex_overlap(a, b)
        expected = taus[np.argmax(hits)] if hits.any() else np.inf
        if np.isfinite(expected):
            finite += 1
            assert ttc[i] == pytest.approx(expected, abs=2.5e-3), i
        else:
            assert ttc[i] == np.inf, i
    assert finite >= 8  # the draw has encounters worth checking


@pytest.mark.parametrize(
    "movement,threshold",
    [("left_from_major", 4.1), ("left_from_minor", 7.1), (None, 7.1), ("through_from_minor", 6.5),
     ("right_from_minor", 6.2), ("through_from_major", 0.0)],
)  # fmt: skip
def test_unsafe_gap_is_the_movements_hcm_critical_gap(movement, threshold):
    """HCM 2010 ch. 19 Exh. 19-10 base critical headways (two-lane major street): 4.1 s left
    from the major road, 7.1 s left from the minor road (6.5 through, 6.2 right)."""
    assert MetricParams().unsafe_gap_tta(movement) == threshold
    assert MetricParams(safe_gap_tta=3.0).unsafe_gap_tta(movement) == 3.0
    geometry = {"stop_line_s": 10.0, "junction_exit_s": 25.0, "movement": movement}
    for gap in (threshold - 0.2, threshold + 0.2):
        if gap <= 0:
            continue
        m = compute_run_metrics(decision_run(4.5, gap), pd.DataFrame(), geometry, EGO_L, EGO_W)
        assert m["went_while_unsafe"] == (gap < threshold), (movement, gap)


@pytest.mark.parametrize(
    "variant,approach,exit_edge,movement",
    [("twoway_stop", "S2C", "C2W", "left_from_minor"), ("twoway_stop", "W2C", "C2N",
      "left_from_major"), ("priority", "E2C", "C2S", "left_from_major"), ("allway_stop", "S2C",
      "C2W", "left_from_minor"), ("twoway_stop", "S2C", "C2N", "through_from_minor")],
)  # fmt: skip
def test_movement_class_from_the_network(variant, approach, exit_edge, movement):
    """Major = the approach has the junction's highest edge priority (sumo_net/README.md:
    E-W major at the two-way stop and the priority junction); every all-way-stop approach
    stops."""
    from pathlib import Path

    import sumolib

    from drivermodel.metrics.road import movement_class

    net_file = Path(__file__).resolve().parents[2] / "sumo_net" / variant / "intersection.net.xml"
    net = sumolib.net.readNet(str(net_file), withInternal=True)
    assert movement_class(net, approach, exit_edge) == movement
