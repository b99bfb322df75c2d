"""Path-following and speed controllers for a driver without a body.

The path is an (N, 2) polyline [m] (or a :class:`~drivermodel.polyline.Polyline`); the
steering controllers return a road-wheel angle [rad] (multiply by ``steering_ratio`` for the
steering-wheel angle), the speed controller a pedal value in [-1, 1] for
:meth:`drivermodel.vehicle.vehicle.Vehicle.step`.
"""

from __future__ import annotations

import bisect
import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from drivermodel.polyline import Polyline, as_polyline
from drivermodel.vehicle.params import VehicleParams


def _wrap(a: float) -> float:
    """Angle wrapped to [-pi, pi)."""
    return (a + math.pi) % (2.0 * math.pi) - math.pi


def pure_pursuit(
    state: Sequence[float], path_xy: Polyline | np.ndarray, lookahead: float, params: VehicleParams
) -> float:
    """Road-wheel angle [rad] that steers the rear axle onto the path (Coulter 1992).

    Coulter, R. C. (1992). Implementation of the pure pursuit path tracking algorithm. CMU-RI-
    TR-92-01. The goal point is where a circle of radius ``lookahead`` [m] about the rear axle
    meets the path ahead of the rear axle's closest point; the arc through it has curvature
    kappa = 2 sin(alpha) / l_d, alpha the goal's bearing from the heading, and the bicycle's
    wheel angle for that arc is delta = atan(L kappa). Clipped at the steering lock.
    """
    path = as_polyline(path_xy)
    x, y, psi = state[0], state[1], state[2]
    c, s = math.cos(psi), math.sin(psi)
    xr, yr = x - params.lr * c, y - params.lr * s  # rear axle, Coulter's reference point
    s0, _ = path.project(xr, yr)
    gx, gy = path.goal_point(xr, yr, s0, lookahead)
    dx, dy = gx - xr, gy - yr
    alpha = _wrap(math.atan2(dy, dx) - psi)
    kappa = 2.0 * math.sin(alpha) / math.hypot(dx, dy)  # Coulter 1992, curvature to the goal
    delta = math.atan(params.wheelbase * kappa)
    lim = params.max_road_wheel_angle
    return max(-lim, min(lim, delta))


@dataclass(frozen=True)
class TwoPointGains:
    """Gains and preview points of the two-point steering model.

    The law, k_I = 3 /s and the clamp theta_nmax = 0.07 rad on the integral input are those
    of Salvucci (2006, Human Factors 48(2), 362-380), which implements Salvucci & Gray (2004)
    with k_far = 16, k_near = 4 for highway lane keeping, where the visual angles stay small.
    On the tight (R = 10-15 m) intersection turns here those gains cut the corner: by
    2.2-2.7 m with a near point 8 m ahead and the far point >= 10 m ahead (the model's near
    region, Neumann & Deml 2011, HCI International, LNCS 6777), by ~0.5 m with one 2 m ahead
    (measured with this car; the first is checked in the tests). For a reference-path
    follower, k_far, k_near and the near distance were re-tuned by a grid search (k_far 2-10,
    k_near 1-14, near 2-8 m, far time 0.8-1.6 s) on left turns of radius 10 and 15 m at 4
    and 7 m/s: worst lateral error of the CG 0.18 m. These defaults are ours, not published
    values; the far point 0.9 s ahead is the model's far region (Neumann & Deml 2011).
    phi is the steering-wheel angle [rad].
    """

    k_far: float = 5.0  # [-] rad of steering wheel per rad of far-point angle change
    k_near: float = 10.0  # [-] rad of steering wheel per rad of near-point angle change
    k_integral: float = 3.0  # [1/s] rad/s of steering wheel per rad of near angle, Salvucci 2006
    theta_near_max: float = 0.07  # [rad] clamp on the integral input, Salvucci 2006
    near_distance: float = 2.0  # [m] arclength ahead of the driver's (CG's) projection
    far_time: float = 0.9  # [s] far point at max(far_min_distance, v * far_time) ahead
    far_min_distance: float = 5.0  # [m] > near_distance

    def __post_init__(self) -> None:
        for name in ("k_far", "k_near", "k_integral", "theta_near_max", "far_time"):
            if not getattr(self, name) >= 0.0:
                raise ValueError(f"TwoPointGains.{name} = {getattr(self, name)!r}: expected >= 0")
        if not (0.0 < self.near_distance < self.far_min_distance):
            raise ValueError(
                f"TwoPointGains.far_min_distance = {self.far_min_distance!r}: expected > "
                f"near_distance = {self.near_distance!r} > 0"
            )


class TwoPointSteering:
    """Stateful two-point visual steering controller (Salvucci & Gray 2004, Perception 33).

    d phi = k_far d theta_far + k_near d theta_near + k_I min(theta_near, theta_nmax) dt
    (the discrete form of Salvucci & Gray 2004, as in Salvucci 2006), theta = visual angle of
    the near / far point from the heading, seen from the CG. ``phi`` is the steering-wheel
    angle, held within the lock (no wind-up); :meth:`steer` returns the road-wheel angle.
    """

    def __init__(self, params: VehicleParams, gains: TwoPointGains | None = None) -> None:
        self.params = params
        self.gains = gains if gains is not None else TwoPointGains()
        self.steering_wheel_angle = 0.0  # [rad] phi
        self._prev: tuple[float, float] | None = None

    def reset(self, steering_wheel_angle: float = 0.0) -> None:
        """Forget the previous visual angles and set phi [rad]."""
        self.steering_wheel_angle = steering_wheel_angle
        self._prev = None

    def visual_angles(self, state: Sequence[float], path: Polyline) -> tuple[float, float]:
        """[rad] (theta_near, theta_far): bearings of the near and far points from the
        heading, left positive."""
        g = self.gains
        x, y, psi, vx = state[0], state[1], state[2], state[3]
        s0, _ = path.project(x, y)
        nx, ny = path.point_at(s0 + g.near_distance)
        fx, fy = path.point_at(s0 + max(g.far_min_distance, vx * g.far_time))
        return (
            _wrap(math.atan2(ny - y, nx - x) - psi),
            _wrap(math.atan2(fy - y, fx - x) - psi),
        )

    def steer(self, state: Sequence[float], path_xy: Polyline | np.ndarray, dt: float) -> float:
        """One controller update over ``dt`` [s]; returns the road-wheel angle [rad]."""
        g = self.gains
        th_n, th_f = self.visual_angles(state, as_polyline(path_xy))
        prev = self._prev if self._prev is not None else (th_n, th_f)
        clamp = max(-g.theta_near_max, min(g.theta_near_max, th_n))
        phi = (
            self.steering_wheel_angle
            + g.k_far * (th_f - prev[1])  # Salvucci & Gray 2004
            + g.k_near * (th_n - prev[0])
            + g.k_integral * clamp * dt
        )
        lim = self.params.max_steering_wheel_angle
        self.steering_wheel_angle = max(-lim, min(lim, phi))
        self._prev = (th_n, th_f)
        return self.steering_wheel_angle / self.params.steering_ratio


two_point_steering = TwoPointSteering  # the name used in the interface sketch


@dataclass(frozen=True)
class SpeedControlGains:
    """Longitudinal controller: a = a_ff + k_p (v_target - v), within comfort limits."""

    k_p: float = 1.0  # [1/s] speed-error gain (a 1 s time constant)
    #: [m/s^2] comfort limits; SUMO's passenger defaults accel 2.6 / decel 4.5 ("convenient"
    #: values, https://sumo.dlr.de/docs/Vehicle_Type_Parameter_Defaults.html), so that the
    #: ego accelerates like the traffic around it.
    max_accel: float = 2.6
    max_decel: float = 4.5

    def __post_init__(self) -> None:
        for name in ("k_p", "max_accel", "max_decel"):
            if not getattr(self, name) > 0.0:
                raise ValueError(
                    f"SpeedControlGains.{name} = {getattr(self, name)!r}: expected > 0"
                )


class SpeedController:
    """Pedal from a target speed: a = a_ff + k_p (v_target - v), clipped to the comfort limits,
    divided by the car's ``max_accel`` (throttle) or ``max_decel`` (brake)."""

    def __init__(self, params: VehicleParams, gains: SpeedControlGains | None = None) -> None:
        self.params = params
        self.gains = gains if gains is not None else SpeedControlGains()

    def pedal(self, vx: float, target_speed: float, target_accel: float = 0.0) -> float:
        """Pedal in [-1, 1] for speed ``vx`` [m/s], target ``target_speed`` [m/s] and
        feed-forward acceleration ``target_accel`` [m/s^2]."""
        g = self.gains
        a = target_accel + g.k_p * (target_speed - vx)
        a = max(-g.max_decel, min(g.max_accel, a))
        if target_speed <= 0.0 and vx <= 0.05:
            a = -g.max_decel  # hold the car at rest
        p = a / self.params.max_accel if a >= 0.0 else a / self.params.max_decel
        return max(-1.0, min(1.0, p))


class SpeedProfile:
    """Target speed along a path: v(s) from the path's curvature, the comfort limits and the
    speeds at its ends (forward/backward passes of v^2 = v0^2 + 2 a ds).

    ``v_max`` [m/s] cruise speed, ``lateral_accel`` [m/s^2] the curve limit (v = sqrt(a_y R),
    e.g. the v_turn of a left turn); ``accel``/``decel`` [m/s^2] bound the changes.
    """

    def __init__(
        self,
        path: Polyline | np.ndarray,
        v_max: float,
        lateral_accel: float = 3.0,
        accel: float = 2.6,
        decel: float = 4.5,
        v_start: float | None = None,
        v_end: float | None = None,
    ) -> None:
        for name, value in (("v_max", v_max), ("lateral_accel", lateral_accel),
                            ("accel", accel), ("decel", decel)):  # fmt: skip
            if not value > 0.0:
                raise ValueError(f"SpeedProfile {name} = {value!r}: expected > 0")
        p = as_polyline(path)
        s = p.s
        k = np.abs(p.curvature())
        v = np.minimum(v_max, np.sqrt(lateral_accel / np.maximum(k, 1e-9)))
        if v_start is not None:
            v[0] = min(v[0], v_start)
        if v_end is not None:
            v[-1] = min(v[-1], v_end)
        ds = np.diff(s)
        for i in range(len(v) - 1):  # forward: acceleration limit
            v[i + 1] = min(v[i + 1], math.sqrt(v[i] ** 2 + 2.0 * accel * ds[i]))
        for i in range(len(v) - 2, -1, -1):  # backward: deceleration limit
            v[i] = min(v[i], math.sqrt(v[i + 1] ** 2 + 2.0 * decel * ds[i]))
        self.s = s  # [m]
        self.v = v  # [m/s]
        self._s = s.tolist()
        self._v = v.tolist()

    def target(self, s: float) -> tuple[float, float]:
        """(v_target [m/s], a_ff [m/s^2]) at arclength ``s``: linear in s between vertices,
        a_ff = v dv/ds; constant beyond the ends."""
        sl, vl = self._s, self._v
        if s <= sl[0]:
            return vl[0], 0.0
        if s >= sl[-1]:
            return vl[-1], 0.0
        i = bisect.bisect_right(sl, s) - 1
        dv_ds = (vl[i + 1] - vl[i]) / (sl[i + 1] - sl[i])
        v = vl[i] + dv_ds * (s - sl[i])
        return v, v * dv_ds


@dataclass(frozen=True)
class ApproachParams:
    """Driving up to a stop line behind other traffic: car following by the Intelligent
    Driver Model (Treiber, Hennecke & Helbing 2000, Phys. Rev. E 62, 1805) and a stop at the
    line with constant deceleration.

    IDM values are Treiber & Kesting's (Traffic Flow Dynamics, 2013, Table 11.2) for city
    traffic: T = 1.0 s, s0 = 2 m, a = 1.0 m/s^2, b = 1.5 m/s^2, delta = 4; the desired speed
    is the driver's.
    """

    desired_speed: float = 11.1  # [m/s] v0 (40 km/h)
    time_headway: float = 1.0  # [s] T
    min_gap: float = 2.0  # [m] s0
    max_accel: float = 1.0  # [m/s^2] a
    comfortable_decel: float = 1.5  # [m/s^2] b
    delta: float = 4.0  # [-] acceleration exponent
    #: [m/s^2] the driver starts braking for its stop line once stopping there needs this
    #: much deceleration (then brakes at exactly the deceleration that stops it at the line)
    stop_decel: float = 2.0
    max_decel: float = 6.0  # [m/s^2] the hardest braking the controller asks for

    def __post_init__(self) -> None:
        for name in (
            "desired_speed",
            "time_headway",
            "max_accel",
            "comfortable_decel",
            "delta",
            "stop_decel",
            "max_decel",
        ):
            if not 0.0 < getattr(self, name) < math.inf:
                raise ValueError(f"ApproachParams.{name} = {getattr(self, name)!r}: expected > 0")
        if not 0.0 <= self.min_gap < math.inf:
            raise ValueError(f"ApproachParams.min_gap = {self.min_gap!r}: expected >= 0")


def idm_acceleration(
    v: float, gap: float, v_lead: float, p: ApproachParams, v0: float | None = None
) -> float:
    """[m/s^2] IDM acceleration at speed ``v`` [m/s] behind a leader ``gap`` [m] ahead
    (bumper to bumper; inf: free road) driving at ``v_lead`` [m/s] (Treiber et al. 2000,
    eq 2-3): a [1 - (v / v0)^delta - (s* / s)^2], s* = s0 + max(0, v T + v dv / (2 sqrt(a b)))."""
    v0 = p.desired_speed if v0 is None else v0
    free = 1.0 - (v / v0) ** p.delta
    if not math.isfinite(gap):
        return p.max_accel * free
    dv = v - v_lead  # approach rate
    s_star = p.min_gap + max(
        0.0, v * p.time_headway + v * dv / (2.0 * math.sqrt(p.max_accel * p.comfortable_decel))
    )
    s = max(gap, 0.1)
    return max(-p.max_decel, p.max_accel * (free - (s_star / s) ** 2))


def stop_line_acceleration(v: float, distance: float, v_line: float, p: ApproachParams) -> float:
    """[m/s^2] the acceleration with which a driver ``distance`` [m] before the point where it
    wants to be at ``v_line`` [m/s] (0: stopped) gets there: free-road IDM until reaching
    ``v_line`` there needs ``stop_decel``, then the constant deceleration that does it,
    a = (v_line^2 - v^2) / (2 d); at or past the point, it brakes to hold ``v_line``."""
    if distance <= 0.0:
        return 0.0 if v <= v_line else -p.max_decel
    need = (v * v - v_line * v_line) / (2.0 * distance)  # [m/s^2] deceleration needed
    if need >= p.stop_decel:
        return -min(need, p.max_decel)
    return idm_acceleration(v, math.inf, 0.0, p)


def pedal_for_acceleration(a: float, params: VehicleParams) -> float:
    """Pedal in [-1, 1] that commands acceleration ``a`` [m/s^2] (``Vehicle.step``'s map:
    + fraction of ``max_accel``, - fraction of ``max_decel``)."""
    p = a / params.max_accel if a >= 0.0 else a / params.max_decel
    return max(-1.0, min(1.0, p))
