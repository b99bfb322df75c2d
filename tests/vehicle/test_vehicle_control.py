"""Path geometry, pure pursuit, two-point steering and speed control on the real vehicle."""

from __future__ import annotations

import math

import numpy as np
import pytest

from drivermodel.polyline import Polyline, as_polyline
from drivermodel.vehicle.control import (
    SpeedController,
    SpeedProfile,
    TwoPointGains,
    TwoPointSteering,
    pure_pursuit,
)
from drivermodel.vehicle.params import VehicleParams
from drivermodel.vehicle.state import VehicleState
from drivermodel.vehicle.vehicle import Vehicle

P = VehicleParams()
DT_BODY = 0.001  # [s]
DT_CONTROL = 0.01  # [s]


def left_turn(radius: float = 12.0, approach: float = 30.0, exit_len: float = 40.0, ds=0.5):
    """Northbound approach ending at (0, 0), a 90-degree left arc of ``radius``, westbound
    exit: the shape of an intersection left turn. Points every ``ds`` [m]."""
    s1 = np.arange(0.0, approach, ds)
    p1 = np.c_[np.zeros_like(s1), s1 - approach]
    th = np.arange(0.0, math.pi / 2, ds / radius)
    p2 = np.c_[-radius + radius * np.cos(th), radius * np.sin(th)]
    s3 = np.arange(0.0, exit_len + ds, ds)
    p3 = np.c_[-radius - s3, np.full_like(s3, radius)]
    return np.vstack([p1, p2, p3])


def drive(xy, steer, v_target, t_end, start=(0.0, -30.0, math.pi / 2, 0.0), params=P):
    """Closed loop at the sim's rates: controller every 10 ms, vehicle every 1 ms. Returns the
    car and the (s, lateral offset) of its CG along the path at each control step."""
    path = Polyline(xy)
    v = Vehicle(params, VehicleState(*start, 0.0, 0.0))
    speed = SpeedController(params)
    n_body = round(DT_CONTROL / DT_BODY)
    track = []
    for _ in range(round(t_end / DT_CONTROL)):
        st = v.state
        delta = steer(st)
        v.advance(delta * params.steering_ratio, speed.pedal(st.vx, v_target), DT_BODY, n_body)
        track.append(path.project(v.state.x, v.state.y))
    return v, np.array(track)


# -- path geometry -------------------------------------------------------------------------
def test_path_projection_and_points():
    p = Polyline(np.array([[0.0, 0.0], [10.0, 0.0], [10.0, 10.0]]))
    assert p.length == pytest.approx(20.0)
    assert p.project(4.0, 1.5) == pytest.approx((4.0, 1.5))  # left of an eastward segment
    assert p.project(11.0, 6.0) == pytest.approx((16.0, -1.0))  # right of the northward one
    assert p.project(-3.0, 0.5) == pytest.approx((-3.0, 0.5))  # before the start: extended
    assert p.project(10.0, 14.0) == pytest.approx((24.0, 0.0))  # after the end: extended
    assert p.point_at(15.0) == pytest.approx((10.0, 5.0))
    assert p.point_at(25.0) == pytest.approx((10.0, 15.0))
    assert p.heading_at(15.0) == pytest.approx(math.pi / 2)


def test_goal_point_is_at_lookahead_distance():
    xy = left_turn()
    p = Polyline(xy)
    for x, y in ((0.3, -5.0), (-2.0, 3.0), (-8.0, 10.5), (-30.0, 12.2)):
        s0, _ = p.project(x, y)
        for ld in (2.0, 4.0, 9.0):
            gx, gy = p.goal_point(x, y, s0, ld)
            assert math.hypot(gx - x, gy - y) == pytest.approx(ld, rel=1e-9)
            gs, ge = p.project(gx, gy)
            assert abs(ge) < 1e-9 and gs > s0  # on the path, ahead


def test_curvature_of_a_circle():
    th = np.linspace(0.0, 1.5, 40)
    for radius, sign in ((12.0, 1.0), (30.0, -1.0)):
        xy = np.c_[radius * np.cos(th), sign * radius * np.sin(th)]  # sign: CCW or CW
        k = Polyline(xy).curvature()
        assert k[1:-1] == pytest.approx(np.full(38, sign / radius), rel=1e-9)


def test_as_path_cache_follows_content():
    xy = left_turn()
    a = as_polyline(xy)
    assert as_polyline(xy) is a
    xy[:, 0] += 1.0  # changed in place: a new Polyline
    b = as_polyline(xy)
    assert b is not a and b.xy[0, 0] == pytest.approx(1.0)


# -- pure pursuit ----------------------------------------------------------------------------
@pytest.mark.parametrize("lookahead", [3.0, 6.0])
def test_pure_pursuit_on_a_circle_kinematic_has_zero_error(lookahead):
    # Closed form: on a circle of radius R, a no-slip car whose rear axle runs on a concentric
    # circle rho with the goal at distance l_d on R is in equilibrium only for rho = R
    # (2 sin(alpha)/l_d = 1/rho with |PG| = l_d gives rho^2 = R^2). So below kinematic_speed
    # the rear-axle lateral error goes to 0 (here: to the 1 mm chord error of the polyline).
    radius = 15.0
    th = np.arange(0.0, 2 * math.pi, 0.2 / radius)
    xy = np.c_[radius * np.sin(th), radius - radius * np.cos(th)]  # CCW from (0,0), heading +x
    p = Polyline(xy)
    v = Vehicle(P, VehicleState(P.lr, 0.5, 0.0, 0.8, 0.0, 0.0))  # rear axle 0.5 m left of it
    for _ in range(4000):  # 40 s, 32 m: a third of the circle
        v.advance(pure_pursuit(v.state, p, lookahead, P) * P.steering_ratio, 0.0, DT_BODY, 10)
    s = v.state
    rho = math.hypot(s.x - P.lr * math.cos(s.psi), s.y - P.lr * math.sin(s.psi) - radius)
    assert rho == pytest.approx(radius, abs=2e-3)


def test_pure_pursuit_on_a_circle_at_speed():
    # dynamic regime, 7 m/s (a_y = 3.3 m/s^2): the slip of the rear axle (pure pursuit assumes
    # none) leaves a steady outward offset, which grows with speed; stated here: 0.05-0.2 m
    radius = 15.0
    th = np.arange(0.0, 2 * math.pi, 0.5 / radius)
    xy = np.c_[radius * np.sin(th), radius - radius * np.cos(th)]
    p = Polyline(xy)
    v = Vehicle(P, VehicleState(P.lr, 0.0, 0.0, 7.0, 0.0, 0.0))
    errs = []
    for k in range(600):  # 6 s, 42 m
        v.advance(pure_pursuit(v.state, p, 6.0, P) * P.steering_ratio, 0.0, DT_BODY, 10)
        if k > 200:
            s = v.state
            xr, yr = s.x - P.lr * math.cos(s.psi), s.y - P.lr * math.sin(s.psi)
            errs.append(math.hypot(xr, yr - radius) - radius)
    assert 0.05 < min(errs) and max(errs) < 0.2  # outside the path circle


def test_pure_pursuit_left_turn_from_rest():
    # stated tolerance: CG within 0.25 m of the path with a 4 m look-ahead at 6 m/s on a
    # 12 m radius left turn; ends aligned on the exit
    xy = left_turn()
    p = Polyline(xy)
    v, track = drive(xy, lambda st: pure_pursuit(st, p, 4.0, P), 6.0, 20.0)
    inside = track[track[:, 0] < p.length]
    assert np.max(np.abs(inside[:, 1])) < 0.25
    assert math.cos(v.state.psi - math.pi) == pytest.approx(1.0, abs=1e-4)  # heading west
    assert abs(track[-1, 1]) < 0.01


def test_pure_pursuit_right_turn_mirrors_left_turn():
    xy = left_turn()
    mirrored = xy * np.array([-1.0, 1.0])
    pl, pr = Polyline(xy), Polyline(mirrored)
    vl, tl = drive(xy, lambda st: pure_pursuit(st, pl, 4.0, P), 6.0, 8.0)
    vr, tr = drive(
        mirrored,
        lambda st: pure_pursuit(st, pr, 4.0, P),
        6.0,
        8.0,
        start=(0.0, -30.0, math.pi / 2, 0.0),
    )
    assert tr[:, 0] == pytest.approx(tl[:, 0], abs=1e-9)
    assert tr[:, 1] == pytest.approx(-tl[:, 1], abs=1e-9)
    assert vr.state.x == pytest.approx(-vl.state.x, abs=1e-9)


def test_pure_pursuit_past_the_end_drives_straight():
    xy = np.array([[0.0, 0.0], [20.0, 0.0]])
    st = VehicleState(25.0, 0.0, 0.0, 5.0, 0.0, 0.0)
    assert pure_pursuit(st, xy, 5.0, P) == pytest.approx(0.0, abs=1e-12)
    st = VehicleState(25.0, 1.0, 0.0, 5.0, 0.0, 0.0)  # left of the extension: steer right
    assert pure_pursuit(st, xy, 5.0, P) < 0.0


# -- two-point -------------------------------------------------------------------------------
@pytest.mark.parametrize(("radius", "speed"), [(12.0, 6.0), (10.0, 4.0), (15.0, 7.0)])
def test_two_point_left_turn(radius, speed):
    # stated tolerance: CG within 0.25 m of the path on 10-15 m radius left turns at 4-7 m/s
    xy = left_turn(radius=radius)
    p = Polyline(xy)
    tp = TwoPointSteering(P)
    v, track = drive(xy, lambda st: tp.steer(st, p, DT_CONTROL), speed, 20.0)
    inside = track[track[:, 0] < p.length]
    assert np.max(np.abs(inside[:, 1])) < 0.25
    assert abs(track[-1, 1]) < 0.05
    assert math.cos(v.state.psi - math.pi) == pytest.approx(1.0, abs=1e-3)


def test_two_point_with_highway_gains_cuts_the_corner():
    # Salvucci 2006's highway gains with an 8 m near point: the car cuts a 12 m left turn by
    # more than 2 m (inside, positive offset), as the TwoPointGains docstring states
    xy = left_turn(radius=12.0)
    p = Polyline(xy)
    g = TwoPointGains(
        k_far=16.0, k_near=4.0, k_integral=3.0, near_distance=8.0, far_min_distance=10.0
    )
    tp = TwoPointSteering(P, g)
    _, track = drive(xy, lambda st: tp.steer(st, p, DT_CONTROL), 6.0, 20.0)
    inside = track[track[:, 0] < p.length]
    assert inside[:, 1].max() > 2.0
    assert -inside[:, 1].min() < 0.05


def test_two_point_gains_validated():
    with pytest.raises(ValueError, match="far_min_distance"):
        TwoPointGains(near_distance=8.0, far_min_distance=5.0)
    with pytest.raises(ValueError, match="k_far"):
        TwoPointGains(k_far=-1.0)


def test_two_point_corrects_a_lateral_offset_on_a_straight():
    # Salvucci & Gray's corrective steering after a drift: start 1 m right of a straight road.
    # With the near angle above theta_nmax the integral term corrects at a limited rate
    # (k_I theta_nmax = 0.21 rad/s of steering wheel): slow (~0.04 m/s at first) but without
    # overshoot, as in the model
    xy = np.array([[0.0, -50.0], [0.0, 600.0]])
    p = Polyline(xy)
    tp = TwoPointSteering(P)
    start = (1.0, -50.0, math.pi / 2, 8.0)
    _, track = drive(xy, lambda st: tp.steer(st, p, DT_CONTROL), 10.0, 40.0, start)
    e = track[:, 1]
    assert e[0] == pytest.approx(-1.0, abs=0.01)
    assert abs(e[-1]) < 5e-3
    assert np.all(np.diff(e) > -1e-6)  # monotone approach
    assert np.max(e) < 1e-3  # no overshoot


# -- speed -----------------------------------------------------------------------------------
def test_speed_controller_reaches_and_holds_target():
    v = Vehicle(P, VehicleState(0.0, 0.0, 0.0, 0.0, 0.0, 0.0))
    ctl = SpeedController(P)
    acc = []
    for _ in range(1000):  # 10 s
        v.advance(0.0, ctl.pedal(v.state.vx, 6.0), DT_BODY, 10)
        acc.append(v.longitudinal_acceleration)
    assert v.state.vx == pytest.approx(6.0, rel=1e-2)
    assert max(acc) <= ctl.gains.max_accel + 1e-9  # comfort limit, not full throttle
    for _ in range(1000):  # stop
        v.advance(0.0, ctl.pedal(v.state.vx, 0.0), DT_BODY, 10)
        assert v.longitudinal_acceleration >= -ctl.gains.max_decel - 1e-9
    assert v.state.vx == 0.0
    assert ctl.pedal(0.0, 0.0) < 0.0  # holds the car at rest


def test_speed_profile_for_a_turn():
    xy = left_turn(radius=12.0)
    prof = SpeedProfile(xy, v_max=13.9, lateral_accel=3.0, accel=2.0, decel=3.0, v_start=0.0)
    p = Polyline(xy)
    mid = 30.0 + 0.25 * math.pi * 12.0  # middle of the arc
    v_turn, _ = prof.target(mid)
    assert v_turn == pytest.approx(math.sqrt(3.0 * 12.0), rel=1e-6)  # v = sqrt(a_y R)
    assert prof.target(0.0)[0] == 0.0
    v2 = prof.v**2
    ds = np.diff(p.s)
    assert np.all(np.diff(v2) <= 2 * 2.0 * ds + 1e-9)
    assert np.all(-np.diff(v2) <= 2 * 3.0 * ds + 1e-9)
    assert prof.v.max() <= 13.9
    v, a = prof.target(10.0)  # accelerating from rest: a_ff = v dv/ds = accel
    assert a == pytest.approx(2.0, rel=0.05)
