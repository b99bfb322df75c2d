"""Regrip (issue 12): a scripted +540 deg wheel turn and back with each strategy.

Real Pinocchio constraint dynamics, muscles and piqp. The turn: a minimum-jerk ramp 0 ->
3 pi rad, held 1 s, back to 0 over the same time, then 1 s held; no external wheel torque.
The ramp takes 10 s hand-over-hand (peak wheel rate 1.77 rad/s) and 12 s push-pull, whose
strokes are half as long (each hand keeps to its half of the wheel): at 6 s push-pull lags
the peak by ~2.5 rad (measured), the strategies' real difference in this model.

Hand-over-hand's ramp was 6 s (peak 2.9 rad/s) with the earlier, stronger shoulder muscles
(DELT3 944.7 N, PECM1 983.4 N). With Holzbaur 2005's (259.88 N, 364.41 N) a regrip cycle
(release, a reach of up to 2.4 rad of rim against the wheel's motion, grasp: ~0.9 s) wins
less than 2.9 rad/s of wheel, so the holding hand reaches its arc's end, the wheel waits and
its catch-up asks a crossed-over arm (shoulder flexion ~2.4 rad, 18-25 N of rim force: body
README, "Regrip") for more than it has. Measured with this module's _run and the defaults
(2026-12-18): 6 s: peak error 0.57 rad, elbow 2.40 rad (> 2.27), 0 fallbacks; 8 s: peak
error 0.011 rad, 2 QP fallbacks (a grasp at a crossed-over posture during the catch-up);
9 s: 1 fallback, switch jump 0.22 rad/s; 10 s: peak error 0.008 rad, 0 fallbacks, largest
switch jump 0.17 rad/s; 12 s / 16 s: 0 fallbacks, jumps 0.16 / 0.15 rad/s. The coupled driver
caps its turn speed so the path needs at most 1.2 rad/s of wheel (coupled_params.py), below
the 10 s ramp's 1.77 rad/s.
"""

import math

import numpy as np
import pytest

from _support import ramp_hold_back
from drivermodel.body import Body, BodyParams
from drivermodel.body.regrip import (
    ARM26_ELBOW_RANGE,
    ARM26_SHOULDER_RANGE,
    HOLDING,
    RegripPlanner,
    reach_arc,
)
from drivermodel.errors import InputError

PEAK = 3 * math.pi  # [rad] +540 deg
RAMPS = {"hand_over_hand": 10.0, "push_pull": 12.0}  # [s] 0 -> peak (module docstring)
JUMP_WINDOW = 5  # [body steps] well inside the Baumgarte (1/60 s) and activation (10 ms) times
DT = 1e-3  # [s]


def _target(t: float, ramp: float) -> tuple[float, float, float]:
    return ramp_hold_back(t, ramp, PEAK)


def _run(strategy: str, ramp: float) -> dict[str, np.ndarray]:
    body = Body(BodyParams(two_hands=True, regrip=strategy))
    n = int(round((2 * ramp + 2.0) / DT))
    out = {k: [] for k in ("t", "target", "theta", "rate", "q", "drift", "state", "rim", "fb")}
    for i in range(n):
        t = i * DT
        if i % 10 == 0:
            body.set_wheel_target(*_target(t, ramp))
            body.control(0.0)
            out["fb"].append(body.qp_fallback)
        body.step(DT, 0.0)
        out["t"].append(t + DT)
        out["target"].append(_target(t + DT, ramp)[0])
        out["theta"].append(body.wheel_angle)
        out["rate"].append(body.wheel_rate)
        out["q"].append(body.q[1:].copy())
        out["drift"].append(body.grip_drifts())
        out["state"].append(body.grip_states)
        out["rim"].append(body.hand_rim_angles())
    res = {k: np.array(v) for k, v in out.items()}
    res["n_regrips"] = np.array(body.n_regrips)
    res["ramp"] = np.array(ramp)
    return res


@pytest.fixture(scope="module", params=["hand_over_hand", "push_pull"])
def turn(request: pytest.FixtureRequest) -> tuple[str, dict[str, np.ndarray]]:
    return request.param, _run(request.param, RAMPS[request.param])


def test_regrip_tracks_540_deg_and_back(turn) -> None:
    _, r = turn
    i_peak = int(round(float(r["ramp"]) / DT)) - 1
    assert abs(r["theta"][i_peak] - PEAK) < 0.3  # [rad] at the peak
    assert abs(r["theta"][-1]) < 0.3  # [rad] back at the centre
    assert np.max(r["theta"]) > PEAK - 0.3
    assert int(r["n_regrips"]) >= 4  # 540 deg is out of reach of two fixed grips
    assert not r["fb"].any()  # every QP solved by piqp


def test_regrip_grips_hold_and_joints_stay_in_range(turn) -> None:
    _, r = turn
    holding = np.isin(r["state"], ("gripped", "releasing"))
    assert holding.any()
    drift = np.where(holding, r["drift"], 0.0)
    assert np.nanmax(drift) < 1e-3  # [m] while gripped
    q = r["q"].reshape(len(r["t"]), 2, 2)
    assert (
        q[:, :, 0].min() >= ARM26_SHOULDER_RANGE[0] and q[:, :, 0].max() <= ARM26_SHOULDER_RANGE[1]
    )
    assert q[:, :, 1].min() >= ARM26_ELBOW_RANGE[0] and q[:, :, 1].max() <= ARM26_ELBOW_RANGE[1]
    assert (r["state"] == "moving").any(axis=0).all()  # each hand let go at least once
    assert not (r["state"] == "moving").all(axis=1).any()  # never both hands off the wheel


def test_regrip_constraint_switch_gives_no_wheel_speed_jump(turn) -> None:
    """At each release and grasp the wheel rate over the next 5 ms departs from its linear
    extrapolation over the 10 ms before by less than 0.2 rad/s (an impulsive re-grasp, e.g. a
    velocity reset or a stiff Baumgarte term, would show here; the slower change of the
    wheel's acceleration when an arm lets go, ~0.3 rad/s over 10 ms, is the controller's)."""
    _, r = turn
    active = np.isin(r["state"], HOLDING)
    switches = np.nonzero((active[1:] != active[:-1]).any(axis=1))[0] + 1
    assert len(switches) >= 8
    worst = 0.0
    for i in switches:
        slope = (r["rate"][i - 1] - r["rate"][i - 11]) / 10  # [rad/s per step]
        j = np.arange(1, JUMP_WINDOW + 1)
        pred = r["rate"][i - 1] + slope * j
        worst = max(worst, float(np.max(np.abs(r["rate"][i - 1 + j] - pred))))
    assert worst < 0.2  # [rad/s]


def test_regrip_strategies_cross_or_not(turn) -> None:
    strategy, r = turn
    x = np.cos(r["rim"])  # [rim radii] hand x positions (right hand index 0)
    crossed = x[:, 0] < x[:, 1] - 0.05
    if strategy == "push_pull":  # each hand on its own half, never crossing
        assert x[:, 0].min() > 0.0 and x[:, 1].max() < 0.0
        assert not crossed.any()
    else:
        assert crossed.any()


def test_reach_arcs_respect_arm26_ranges() -> None:
    p = BodyParams(two_hands=True)
    for strategy in ("hand_over_hand", "push_pull"):
        pl = RegripPlanner(p, strategy)
        for k, (lo, hi) in enumerate(pl.arcs):
            assert lo < (0.0, math.pi)[k] < hi
            assert hi - lo > 1.0  # [rad] room to turn
    lo, hi = reach_arc(p, 1, 0.0873, 0.0)
    body = Body(p)
    for angle in np.linspace(lo, hi, 50):
        q = body.posture_for_wheel(angle)[0]  # right hand at rim angle = wheel angle + 0
        assert ARM26_SHOULDER_RANGE[0] + 0.087 <= q[0] <= ARM26_SHOULDER_RANGE[1] - 0.087
        assert ARM26_ELBOW_RANGE[0] + 0.087 <= q[1] <= ARM26_ELBOW_RANGE[1] - 0.087


def test_regrip_needs_two_hands_and_a_known_strategy() -> None:
    with pytest.raises(InputError):
        Body(BodyParams(regrip="hand_over_hand"))
    with pytest.raises(InputError):
        Body(BodyParams(two_hands=True, regrip="shuffle"))


def test_regrip_none_never_releases() -> None:
    body = Body(BodyParams(two_hands=True))
    for i in range(1500):
        if i % 10 == 0:
            body.set_wheel_target(*_target(i * DT, 6.0))
            body.control(0.0)
        body.step(DT, 0.0)
    assert body.grip_states == ("gripped", "gripped") and body.n_regrips == 0
