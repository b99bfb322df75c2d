"""Regrip: release a hand from the rim, reach through free space, grasp the rim again.

A wheel turn beyond what both hands can follow while holding (the planar Arm26 arms reach
about +/- 1 rad of rim each way from their home grips within Arm26's joint ranges) needs
regrips, as real drivers make them (1-1.5 turns of the wheel at 16:1 in tight turns). Two
strategies, a neuromechanical phenotype choice:

- ``hand_over_hand``: each hand may grip anywhere on the arc of the rim that its arm reaches
  within Arm26's joint ranges (a margin inside them); these arcs overlap (right hand about
  -20 .. 260 deg, left about -80 .. 200 deg of rim angle, 0 = the driver's 3 o'clock, CCW
  positive), so a hand that regrips passes the other one: the hands cross.
- ``push_pull`` (shuffle): each hand keeps to its own half of the wheel (right hand x > 0,
  left hand x < 0): the hands never cross; one pushes or pulls while the other slides back.

Per hand the grip cycles through four states (``GRIP_STATES``):

``gripped`` -> ``releasing`` (still held; its share of the wheel's load, the augmented object
of ``control.py``, ramps to the other hand) -> ``moving`` (its grip constraint is removed from
the active constraint list; the hand tracks a minimum-jerk reach along its arc, Flash & Hogan
1985, the target rim point riding on the sensed wheel, on a path that cuts inside the rim so
that the free arm is not asked for the centripetal force of a fast run around the rim) ->
``grasping`` (the constraint is added back at the rim point nearest the hand, so the
remaining position error is radial and does no work on the wheel; Baumgarte removes it,
e'' + 2 w e' + w^2 e = 0 with a softer w while grasping, no impulse; the load share ramps
back) -> ``gripped`` once the grip drift is below ``settle_drift``.

The planner (``RegripPlanner.plan``) decides when and where from the wheel angle still needed
(the target's look-ahead ``goal``), the room each hand has left on its arc in the direction of
the turn, and the time left before the other hand runs out of room (which sets the reach
duration), and it keeps at least one hand on the wheel. While one hand holds, the wheel target
is limited to what that hand can reach (``wheel_limits``): the driver waits for the regrip
rather than driving an arm past its joint range.
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass, field

import numpy as np

from drivermodel.body.multibody import arm_ik, hand_grip_angles
from drivermodel.body.params import REGRIP_STRATEGIES, BodyParams

GRIP_STATES = ("gripped", "releasing", "moving", "grasping")
HOLDING = ("gripped", "releasing", "grasping")  # states with the grip constraint active

#: [rad] Arm26 coordinate ranges (arm26.osim: r_shoulder_elev, r_elbow_flex)
ARM26_SHOULDER_RANGE = (-math.pi / 2, math.pi)
ARM26_ELBOW_RANGE = (0.0, 2.26892803)


@dataclass(frozen=True)
class RegripParams:
    """Tuning of the regrip planner (defaults chosen for the tight turns of issue 12)."""

    joint_margin: float = 0.0873  # [rad] planned postures stay this far inside Arm26's ranges
    arc_margin: float = 0.12  # [rad] of rim: grasp this far inside the arc's trailing end
    # [rad] push-pull: a hand keeps this far from 12 and 6 o'clock (a released hand carries
    # on with the rim, up to ~0.14 rad at 1.4 rad/s of wheel, before its reach turns it back)
    half_margin: float = 0.20
    # [s] load ramp before a release and after a grasp (0.04 s with the earlier, stronger
    # shoulder muscles; with Holzbaur's DELT3/PECM1 a grasp at a crossed-over posture could
    # not take its share of a lagging wheel's catch-up that fast: body README, "Regrip")
    release_time: float = 0.08
    # [rad/s] of rim angle: mean speed of an unhurried reach (4.0 with the stronger shoulder;
    # a faster reach asks the free arm for more shoulder torque than DELT3/PECM1 give at
    # high flexion, ~20 N m: body README, "Regrip")
    reach_speed: float = 2.5
    reach_time_min: float = 0.25  # [s] shortest reach (a fast human reach is ~0.2-0.3 s)
    reach_time_max: float = 0.70  # [s] longest reach
    reach_max: float = 2.4  # [rad] of rim: the longest reach (a hand re-grasps within ~140 deg)
    reach_depth: float = 0.5  # [-] a reach's path cuts this far inside the rim at mid-reach / r
    reach_bandwidth: float = 2.0  # [-] a free hand's task bandwidth / the gripped one's
    error_max: float = 0.25  # [rad] wheel error the controller is given at most (saturation)
    error_slew: float = 1.0  # [rad/s] fastest change of that error command
    rate_slew: float = 15.0  # [rad/s^2] fastest change of the rate feed-forward
    grasp_radial_tol: float = 0.003  # [m] grasp once the hand is this close to the rim ...
    grasp_speed_tol: float = 0.02  # [m/s] ... and moves this close to the rim's speed
    grasp_timeout: float = 0.20  # [s] after the reach's end: grasp where the hand is
    grasp_omega: float = 30.0  # [rad/s] Baumgarte w while grasping (gripped: BodyParams')
    settle_drift: float = 1e-4  # [m] grasping -> gripped below this grip drift
    room_min: float = 0.30  # [rad] release a hand at the latest with this much room left
    min_gain: float = 0.50  # [rad] of room a regrip must gain to be worth it
    goal_deadband: float = 0.05  # [rad] wheel angle still needed below which no hand regrips
    horizon: float = 0.5  # [s] default look-ahead of the goal: angle + rate * horizon


def _in_range(q: np.ndarray, margin: float) -> bool:
    lo_s, hi_s = ARM26_SHOULDER_RANGE
    lo_e, hi_e = ARM26_ELBOW_RANGE
    return lo_s + margin <= q[0] <= hi_s - margin and lo_e + margin <= q[1] <= hi_e - margin


def reach_arc(p: BodyParams, side: int, margin: float, home: float) -> tuple[float, float]:
    """(lo, hi) [rad] the contiguous arc of rim angles around ``home`` within Arm26's ranges.

    Rim angles in the wheel-plane (fixed) frame, CCW, lo < home < hi; found on a 0.25 deg grid
    refined by bisection to 1e-6 rad. Cached per arm geometry (a batch builds many bodies).
    """
    geometry = (p.wheel_radius, p.shoulder_x, p.shoulder_y, p.base_rotation, p.hand_length)
    return _reach_arc(geometry, side, margin, home)


@functools.lru_cache(maxsize=64)
def _reach_arc(
    geometry: tuple[float, ...], side: int, margin: float, home: float
) -> tuple[float, float]:
    r, sx, sy, rot, hand = geometry
    p = BodyParams(
        wheel_radius=r, shoulder_x=sx, shoulder_y=sy, base_rotation=rot, hand_length=hand
    )

    def ok(angle: float) -> bool:
        target = np.array([p.wheel_radius * math.cos(angle), p.wheel_radius * math.sin(angle)])
        try:
            return _in_range(arm_ik(p, side, target), margin)
        except ValueError:
            return False

    if not ok(home):
        raise ValueError(f"the {side:+d} arm's home grip is outside Arm26's joint ranges")
    ends = []
    for sign in (-1.0, 1.0):
        step = math.radians(0.25)
        a = 0.0
        while a < 2 * math.pi and ok(home + sign * (a + step)):
            a += step
        lo, hi = a, a + step  # ok at lo, not at hi (or a full circle)
        while hi - lo > 1e-6:
            mid = 0.5 * (lo + hi)
            lo, hi = (mid, hi) if ok(home + sign * mid) else (lo, mid)
        ends.append(home + sign * lo)
    return ends[0], ends[1]


def min_jerk(tau: float) -> tuple[float, float, float]:
    """s, ds/dtau, d2s/dtau2 of the minimum-jerk profile 10 t^3 - 15 t^4 + 6 t^5 (Flash 1985)."""
    t = min(max(tau, 0.0), 1.0)
    s = t * t * t * (10.0 - 15.0 * t + 6.0 * t * t)
    ds = 30.0 * t * t * (1.0 - t) ** 2
    dds = 60.0 * t * (1.0 - t) * (1.0 - 2.0 * t)
    return s, ds, dds


@dataclass
class HandGrip:
    """One hand's grip: state, rim angle psi in the wheel frame [rad], load weight, reach plan."""

    psi: float  # [rad] rim angle on the wheel (world rim angle = psi + wheel angle)
    state: str = "gripped"
    weight: float = 1.0  # [-] 0..1, the hand's weight in the wheel-load share
    t_state: float = 0.0  # [s] when the state began
    psi0: float = 0.0  # [rad] reach start (wheel frame)
    psi1: float = 0.0  # [rad] reach end (wheel frame)
    world_goal: float = 0.0  # [rad] reach end as a world rim angle (at the reach's start)
    duration: float = 0.0  # [s] reach duration
    psi_rate: float = 0.0  # [rad/s] reach: d psi / dt
    psi_acc: float = 0.0  # [rad/s^2]
    rho: float = math.nan  # [m] reach: the target's distance from the wheel centre (rim: r)
    rho_rate: float = 0.0  # [m/s]
    rho_acc: float = 0.0  # [m/s^2]
    depth: float = 0.0  # [-] reach: how far the path cuts inside the rim at mid-reach / r
    n_regrips: int = 0
    drift: float = 0.0  # [m] grip drift while grasping (from the body)


@dataclass
class RegripPlanner:
    """Decides releases and grasps of the hands; owns their grip states (module docstring)."""

    body_params: BodyParams
    strategy: str
    params: RegripParams = field(default_factory=RegripParams)

    def __post_init__(self) -> None:
        p, rp = self.body_params, self.params
        if self.strategy not in REGRIP_STRATEGIES:
            raise ValueError(f"regrip strategy {self.strategy!r}: one of {REGRIP_STRATEGIES}")
        homes = hand_grip_angles(p)
        self.arcs: list[tuple[float, float]] = []
        for k, home in enumerate(homes if self.strategy != "none" else ()):
            lo, hi = reach_arc(p, 1 if k == 0 else -1, rp.joint_margin, home)
            if self.strategy == "push_pull":  # own half: right |angle| < pi/2, left > pi/2
                c = 0.0 if k == 0 else math.pi
                lo = max(lo, c - math.pi / 2 + rp.half_margin)
                hi = min(hi, c + math.pi / 2 - rp.half_margin)
            self.arcs.append((lo, hi))
        self.hands = [HandGrip(psi=h, rho=p.wheel_radius) for h in homes]

    @property
    def enabled(self) -> bool:
        return self.strategy != "none" and len(self.hands) == 2

    def reset(self) -> None:
        r = self.body_params.wheel_radius
        self.hands = [HandGrip(psi=h, rho=r) for h in hand_grip_angles(self.body_params)]

    def wheel_limits(self) -> tuple[float, float]:
        """[rad] the wheel angles the holding hands can follow within their arcs."""
        lo_w, hi_w = -math.inf, math.inf
        for k, h in enumerate(self.hands):
            if h.state in HOLDING:
                lo, hi = self.arcs[k]
                lo_w = max(lo_w, lo - h.psi)
                hi_w = min(hi_w, hi - h.psi)
        return lo_w, hi_w

    def _room(self, k: int, theta: float, d: float) -> float:
        lo, hi = self.arcs[k]
        a = self.hands[k].psi + theta
        return hi - a if d > 0 else a - lo

    def plan(self, t: float, theta: float, rate: float, goal: float) -> list[int]:
        """Advance the grip states at time t [s]; wheel angle theta [rad], rate [rad/s].

        ``goal`` [rad] is the wheel angle the driver is heading for. Returns the hands whose
        grip constraint must be removed now (``moving``); grasps are made by ``grasp``.
        """
        rp = self.params
        released = []
        for k, h in enumerate(self.hands):
            dt_s = t - h.t_state
            if h.state == "releasing":
                h.weight = max(1.0 - dt_s / rp.release_time, 0.0)
                if h.weight <= 0.0:
                    self._start_reach(k, t, theta, rate)
                    released.append(k)
            elif h.state == "grasping":
                h.weight = min(dt_s / rp.release_time, 1.0)
            elif h.state == "moving":
                tau = min(dt_s / h.duration, 1.0)
                if tau < 1.0:
                    # the end re-aimed each step at the wheel's predicted travel over the time
                    # left, so the hand lands at its world goal however the wheel moves
                    # meanwhile; once the reach is over the end stays fixed on the wheel, so
                    # the target rides with the rim (position and velocity agree: a target
                    # fixed in the world with the rim's velocity as its velocity would leave
                    # the hand k_v / k_x * rim speed behind it and never let it grasp)
                    h.psi1 = h.world_goal - theta - rate * (1.0 - tau) * h.duration
                s, ds, dds = min_jerk(tau)
                dpsi = h.psi1 - h.psi0
                h.psi = h.psi0 + dpsi * s
                h.psi_rate = dpsi * ds / h.duration
                h.psi_acc = dpsi * dds / h.duration**2
                # the path cuts inside the rim: rho = r (1 - depth b(tau)), b = 64 tau^3 (1 - tau)^3
                # (1 at mid-reach, value, rate and acceleration 0 at both ends)
                r, dep, T = self.body_params.wheel_radius, h.depth, h.duration
                u = tau * (1.0 - tau)
                b = 64.0 * u**3
                db = 192.0 * u**2 * (1.0 - 2.0 * tau)  # d b / d tau
                ddb = 384.0 * u * (1.0 - 2.0 * tau) ** 2 - 384.0 * u**2  # d^2 b / d tau^2
                h.rho = r * (1.0 - dep * b)
                h.rho_rate = -r * dep * db / T
                h.rho_acc = -r * dep * ddb / T**2
        if all(self._steady(h) for h in self.hands):
            self._maybe_release(t, theta, rate, goal)
        return released

    def _steady(self, h: HandGrip) -> bool:
        """Holding firmly: gripped, or grasping with its load back and the drift < 1 mm."""
        return h.state == "gripped" or (
            h.state == "grasping" and h.weight >= 1.0 and h.drift < 1e-3
        )

    def _maybe_release(self, t: float, theta: float, rate: float, goal: float) -> None:
        rp = self.params
        need = goal - theta
        if abs(need) < rp.goal_deadband:
            return
        d = math.copysign(1.0, need)
        rooms = [self._room(k, theta, d) for k in range(2)]
        k = 0 if rooms[0] <= rooms[1] else 1
        if self.hands[k].state != "gripped":  # the hand still closing its grasp stays
            return
        lo, hi = self.arcs[k]
        gain = min(hi - lo - rp.arc_margin - rooms[k], rp.reach_max)  # room won by the regrip
        t_regrip = 2 * rp.release_time + rp.reach_time_min
        trigger = max(rp.room_min, abs(rate) * t_regrip)
        if abs(need) > rooms[k] and rooms[k] < trigger + rp.min_gain and gain > rp.min_gain:
            h = self.hands[k]
            h.state, h.t_state = "releasing", t
            a = h.psi + theta
            h.world_goal = (  # the trailing end of the arc, at most reach_max away
                max(lo + rp.arc_margin, a - rp.reach_max)
                if d > 0
                else min(hi - rp.arc_margin, a + rp.reach_max)
            )

    def _start_reach(self, k: int, t: float, theta: float, rate: float) -> None:
        """The reach: psi0 -> psi1 (fixed on the wheel), min-jerk, its duration from the time
        left before the holding hand runs out of room at the current wheel rate."""
        rp = self.params
        h = self.hands[k]
        h.psi0 = h.psi
        h.psi1 = h.world_goal - theta
        dist = abs(h.psi1 - h.psi0)
        duration = min(max(dist / rp.reach_speed, rp.reach_time_min), rp.reach_time_max)
        other = 1 - k
        if abs(rate) > 1e-6:
            t_left = self._room(other, theta, math.copysign(1.0, rate)) / abs(rate)
            duration = max(min(duration, t_left - rp.release_time), rp.reach_time_min)
        h.state, h.t_state, h.duration = "moving", t, duration
        h.depth = self._reach_depth(k, theta, rate, h.psi0, h.world_goal, duration)
        h.weight = 0.0
        h.psi_rate = h.psi_acc = 0.0

    def _reach_depth(
        self, k: int, theta: float, rate: float, psi0: float, goal: float, duration: float
    ) -> float:
        """[-] the deepest cut inside the rim, up to ``reach_depth``, whose path (at the wheel's
        current rate) keeps every posture within Arm26's ranges (halved until it does)."""
        p, rp = self.body_params, self.params
        side = 1 if k == 0 else -1
        dpsi = goal - theta - rate * duration - psi0  # the reach in the wheel frame
        depth = rp.reach_depth
        for _ in range(4):
            ok = True
            for tau in np.linspace(0.1, 0.9, 9):
                s = min_jerk(float(tau))[0]
                a = theta + rate * tau * duration + psi0 + dpsi * s  # [rad] world rim angle
                rho = p.wheel_radius * (1.0 - depth * 64.0 * (tau * (1.0 - tau)) ** 3)  # [m]
                try:
                    q = arm_ik(p, side, np.array([rho * math.cos(a), rho * math.sin(a)]))
                except ValueError:
                    ok = False
                    break
                if not _in_range(q, 0.0):
                    ok = False
                    break
            if ok:
                return depth
            depth *= 0.5
        return 0.0

    def ready_to_grasp(
        self, k: int, t: float, theta: float, rate: float, hand_xy: np.ndarray, hand_v: np.ndarray
    ) -> bool:
        """Whether moving hand k may grasp now: reach done and close to the rim and its speed."""
        h, rp, r = self.hands[k], self.params, self.body_params.wheel_radius
        if h.state != "moving" or t - h.t_state < h.duration:
            return False
        if t - h.t_state >= h.duration + rp.grasp_timeout:
            return True
        rho = math.hypot(hand_xy[0], hand_xy[1])
        tangent = np.array([-hand_xy[1], hand_xy[0]]) / rho
        v_rel = float(tangent @ hand_v) - rho * rate  # [m/s] hand vs the rim under it
        return abs(rho - r) < rp.grasp_radial_tol and abs(v_rel) < rp.grasp_speed_tol

    def grasp(self, k: int, t: float, theta: float, hand_xy: np.ndarray) -> float:
        """Hand k grasps the rim point nearest to it; returns that point's psi [rad]."""
        h = self.hands[k]
        world = math.atan2(hand_xy[1], hand_xy[0])
        target = h.psi + theta
        world += 2 * math.pi * round((target - world) / (2 * math.pi))  # the reach's branch
        h.psi = world - theta
        h.state, h.t_state = "grasping", t
        h.weight, h.psi_rate, h.psi_acc = 0.0, 0.0, 0.0
        h.rho, h.rho_rate, h.rho_acc = self.body_params.wheel_radius, 0.0, 0.0
        h.n_regrips += 1
        return h.psi

    def settle(self, k: int, t: float, drift: float) -> None:
        """grasping -> gripped once the load share is back and the drift [m] is settled."""
        h = self.hands[k]
        h.drift = drift
        if h.state == "grasping" and h.weight >= 1.0 and drift < self.params.settle_drift:
            h.state, h.t_state = "gripped", t
