"""Curvature-preview steering for the coupled driver on any junction (issue 12).

Pure pursuit with a fixed look-ahead cuts a corner whose radius is near the look-ahead (a
default SUMO corner, R ~ 4-8 m, against the 5 m look-ahead), so on such networks the coupled
driver steers by the path's own curvature, read from the network's lane shapes:

    delta = atan(L (kappa(s_r + d_p) - k_y e_y - k_psi e_psi))

the kinematic bicycle's rear-axle path-tracking law (Rajamani 2012, sec. 2.3 / 3.3: a rear
axle on a path of curvature kappa needs tan(delta) = L kappa), with the curvature previewed
d_p = v T_p ahead (the arm and the car lag the wheel target) and a feedback on the rear
axle's lateral offset e_y [m] and heading error e_psi [rad]; with s the distance travelled
the errors obey e'' + k_psi e' + k_y e = 0 (critically damped for k_psi = 2 sqrt(k_y)).

It also gives the regrip planner its goal (the wheel angle the turn will need next) and the
turn speed at which the arms can follow: the wheel rate a path needs at speed v is
ratio * L * |d kappa / ds| * v (small angles), so v <= rate_max / (ratio L max |dkappa/ds|).
"""

from __future__ import annotations

import math

import numpy as np

from drivermodel.polyline import Polyline
from drivermodel.vehicle.params import VehicleParams

RESAMPLE = 0.25  # [m] curvature grid along the path
LONG_SEGMENT = 10.0  # [m] longer lane-shape segments are straights, not curve samples


class CurvaturePreview:
    """The reference path's smoothed curvature and the steering law of the module docstring."""

    def __init__(self, path: Polyline, vehicle: VehicleParams) -> None:
        self.path = path
        self.vehicle = vehicle
        s = np.arange(0.0, path.length, RESAMPLE)
        # heading and curvature from chords over a base of a few of the lane shapes' vertex
        # spacings (netconvert samples a junction's curves every 1-3 m, depending on its
        # options): a polyline's own heading is piecewise constant and its vertex curvature
        # spiky, either of which would kick the steering law
        seg = np.diff(path.s)
        short = seg[seg < LONG_SEGMENT]
        base = float(np.clip(2.0 * short.max(), 1.0, 6.0)) if short.size else 1.0  # [m]
        self.base = base

        def chord_heading(si: np.ndarray) -> np.ndarray:
            a = np.array(
                [path.point_at(float(np.clip(x - 0.5 * base, 0, path.length))) for x in si]
            )
            b = np.array(
                [path.point_at(float(np.clip(x + 0.5 * base, 0, path.length))) for x in si]
            )
            return np.unwrap(np.arctan2(b[:, 1] - a[:, 1], b[:, 0] - a[:, 0]))

        h = chord_heading(s)
        kappa = np.gradient(h, s)  # [1/m] d heading / ds
        n = max(int(round(base / RESAMPLE)), 1)
        kernel = np.ones(n) / n
        self.s = s  # [m]
        self.kappa = np.convolve(kappa, kernel, mode="same")  # [1/m], left positive
        self.dkappa = np.gradient(self.kappa, s)  # [1/m^2]
        self._k = self.kappa.tolist()  # plain floats for the per-step look-ups
        self._h = h.tolist()

    def kappa_at(self, s: float) -> float:
        """[1/m] smoothed path curvature at arclength s [m] (linear on the uniform grid)."""
        return _lerp(self._k, s)

    def heading_at(self, s: float) -> float:
        """[rad] smooth path heading at arclength s [m] (math convention, unwrapped)."""
        return _lerp(self._h, s)

    def road_wheel(
        self, state: tuple[float, ...], preview: float, k_y: float, k_psi: float
    ) -> tuple[float, float]:
        """Road-wheel angle [rad] of the law, clipped at lock, and the rear axle's s [m]."""
        vp = self.vehicle
        x, y, psi = state[0], state[1], state[2]
        c, sn = math.cos(psi), math.sin(psi)
        xr, yr = x - vp.lr * c, y - vp.lr * sn  # rear axle
        s, e_y = self.path.project(xr, yr)  # e_y positive left of the path
        e_psi = _wrap(psi - self.heading_at(s))
        kappa = self.kappa_at(s + preview) - k_y * e_y - k_psi * e_psi
        delta = math.atan(vp.wheelbase * kappa)
        lim = vp.max_road_wheel_angle
        return max(-lim, min(lim, delta)), s

    def wheel_rate(self, s: float, v: float, h: float = 0.05) -> float:
        """[rad/s] steering-wheel rate of the previewed curvature's feed-forward at speed v
        [m/s]: ratio d/dt atan(L kappa(s)), a central difference over v h [m]."""
        vp = self.vehicle
        d = v * h
        k1, k2 = self.kappa_at(s - 0.5 * d), self.kappa_at(s + 0.5 * d)
        d_delta = math.atan(vp.wheelbase * k2) - math.atan(vp.wheelbase * k1)
        return vp.steering_ratio * d_delta / h

    def goal(self, s: float, window: float) -> float:
        """[rad] steering-wheel angle of the curvature in [s, s + window] farthest from the
        curvature at s: where the wheel is heading next (regrip planner's goal)."""
        i0, i1 = np.searchsorted(self.s, [s, s + window])
        seg = self.kappa[i0 : max(i1, i0 + 1)]
        if seg.size == 0:
            return 0.0
        k_now = self.kappa_at(s)
        k = float(seg[np.argmax(np.abs(seg - k_now))])
        vp = self.vehicle
        delta = max(
            -vp.max_road_wheel_angle, min(vp.max_road_wheel_angle, math.atan(vp.wheelbase * k))
        )
        return delta * vp.steering_ratio

    def speed_cap(self, s: float, window: float, rate_max: float) -> float:
        """[m/s] the speed at which the path in [s, s + window] needs wheel rates <= rate_max."""
        i0, i1 = np.searchsorted(self.s, [s, s + window])
        seg = self.dkappa[i0 : max(i1, i0 + 1)]
        worst = float(np.max(np.abs(seg))) if seg.size else 0.0
        vp = self.vehicle
        need = vp.steering_ratio * vp.wheelbase * worst  # [rad/m] wheel angle per metre
        return math.inf if need <= 1e-9 else rate_max / need


def _lerp(values: list[float], s: float) -> float:
    """Linear interpolation on the uniform RESAMPLE grid, clamped at its ends."""
    u = s / RESAMPLE
    i = int(u)
    if u <= 0.0:
        return values[0]
    if i >= len(values) - 1:
        return values[-1]
    f = u - i
    return values[i] + f * (values[i + 1] - values[i])


def _wrap(a: float) -> float:
    return (a + math.pi) % (2 * math.pi) - math.pi
