"""The single-trial stepper and the batched simulator: semantics, bias, determinism."""

import math

import numpy as np
import pytest

from drivermodel.cognition import (
    BoundFixed,
    DecisionModel,
    DecisionProcess,
    DriftAttentionGated,
    DriftConstant,
    GapEvidence,
    NdtFixed,
    StartFixed,
    error_rate,
    get_phenotype,
    mean_decision_time,
    simulate_gap_trials,
)

EV = GapEvidence(tta=5.0, distance=100.0, gap_id="car")


def constant_model(A, z=1.0, x0=0.0, ndt=0.0):
    return DecisionModel(
        drift=DriftConstant(A), bound=BoundFixed(z), start=StartFixed(x0), ndt=NdtFixed(ndt)
    )


def run_trial(proc, dt, ev=EV, t_max=30.0):
    t = 0.0
    while proc.committed is None and t < t_max:
        proc.step(t, dt, ev)
        t += dt
    return proc.committed, proc.t_commit


def test_determinism_same_seed_same_trajectory():
    model = get_phenotype("distracted").model
    traces = []
    for seed in (7, 7, 8):
        proc = DecisionProcess(model, np.random.default_rng(seed))
        xs = []
        for i in range(2000):
            proc.step(i * 0.001, 0.001, GapEvidence(6.0 - i * 0.001, 150.0, gap_id="a"))
            xs.append((proc.x, proc.attending, proc.decision))
        traces.append(xs)
    assert traces[0] == traces[1]
    assert traces[0] != traces[2]
    a = simulate_gap_trials(model, 5.0, 120.0, 1000, np.random.default_rng(1))
    b = simulate_gap_trials(model, 5.0, 120.0, 1000, np.random.default_rng(1))
    np.testing.assert_array_equal(a.choice, b.choice)
    np.testing.assert_array_equal(a.rt, b.rt)


def test_go_latches_after_ndt_and_x_keeps_evolving():
    proc = DecisionProcess(constant_model(5.0, ndt=0.3), np.random.default_rng(0))
    xs = []
    t = 0.0
    while t < 2.0:
        proc.step(t, 0.001, EV)
        t += 0.001
        xs.append(proc.x)
        if proc.committed == "go" and not proc.go:
            assert proc.decision is None  # committed, but the response is not out yet
    assert proc.go and proc.decision == "go"
    assert proc.t_go == pytest.approx(proc.t_commit + 0.3)
    assert xs[-1] > 2 * proc.upper  # not absorbed: the variable drifted on past the bound
    proc.step(t, 0.001, EV, external_drift=-1e4)  # a large push back does not undo the go
    assert proc.go and proc.x < xs[-1]
    proc.step(t + 0.001, 0.001, GapEvidence(3.0, 60.0, gap_id="next"))  # nor does a new gap
    assert proc.go and proc.decision == "go"


def test_committed_go_survives_a_gap_change_during_the_non_decision_time():
    proc = DecisionProcess(constant_model(50.0, ndt=0.5), np.random.default_rng(1))
    t = 0.0
    while proc.committed is None:
        proc.step(t, 0.001, EV)
        t += 0.001
    assert not proc.go
    proc.step(t, 0.001, GapEvidence(2.0, 40.0, gap_id="other"))
    while t < proc.t_commit + 0.6:
        t += 0.001
        proc.step(t, 0.001, GapEvidence(2.0, 40.0, gap_id="other"))
    assert proc.go and proc.n_gaps == 2


def test_wait_then_restart_on_new_gap():
    model = DecisionModel(
        drift=DriftConstant(0.0), bound=BoundFixed(0.5), start=StartFixed(0.1), ndt=NdtFixed(0.0)
    )
    proc = DecisionProcess(model, np.random.default_rng(5))
    t = 0.0
    bad = GapEvidence(2.0, 30.0, gap_id="near")
    while proc.decision is None:
        proc.step(t, 0.002, bad, external_drift=-20.0)  # strong evidence against going
        t += 0.002
    assert proc.decision == "wait" and proc.n_rejected == 1 and not proc.go
    proc.step(t, 0.002, bad, external_drift=-20.0)  # same gap: stays rejected, no restart
    assert proc.decision == "wait" and proc.n_rejected == 1
    proc.step(t, 0.002, GapEvidence(8.0, 200.0, gap_id="far"), external_drift=20.0)
    assert proc.decision is None and proc.n_gaps == 2
    assert abs(proc.x - 0.1) < 0.5  # restarted from the start point
    while proc.decision is None:
        t += 0.002
        proc.step(t, 0.002, GapEvidence(8.0, 200.0, gap_id="far"), external_drift=20.0)
    assert proc.decision == "go" and proc.n_rejected == 1


@pytest.mark.parametrize("A,z,x0", [(0.8, 1.0, 0.3), (-0.5, 0.7, 0.0)])
def test_stepper_matches_closed_forms(A, z, x0):
    n, dt = 4000, 0.01
    proc = DecisionProcess(constant_model(A, z, x0), np.random.default_rng(11))
    hits, times = [], []
    for _ in range(n):
        proc.reset()
        c, tc = run_trial(proc, dt)
        hits.append(c == "wait")
        times.append(tc)
    er = error_rate(A, z, 1.0, x0)
    assert abs(np.mean(hits) - er) < 3 * math.sqrt(er * (1 - er) / n)
    assert abs(np.mean(times) - mean_decision_time(A, z, 1.0, x0)) < 3 * np.std(times) / math.sqrt(
        n
    )


def test_bridge_correction_removes_step_bias():
    A, z = 0.8, 1.0
    exact = mean_decision_time(A, z, 1.0, 0.0)
    n = 100_000
    err = {}
    for bridge in (False, True):
        res = simulate_gap_trials(
            constant_model(A, z),
            5.0,
            100.0,
            n,
            np.random.default_rng(2),
            window=15.0,
            dt=0.01,
            bridge=bridge,
        )
        se = res.t_decision.std() / math.sqrt(n)
        err[bridge] = (res.t_decision.mean() - exact) / se
    assert err[False] > 10  # plain Euler misses crossings between steps: too slow
    assert abs(err[True]) < 3


def test_lapses_follow_their_rates():
    drift = DriftAttentionGated(lapse_rate=10.0, lapse_duration=0.05)
    proc = DecisionProcess(DecisionModel(drift=drift), np.random.default_rng(4))
    att = []
    for i in range(200_000):
        proc.step(i * 0.001, 0.001, GapEvidence(np.inf, np.inf, gap_id="none"))
        att.append(proc.attending)
    # stationary attending fraction of the two-state chain: 1 / (1 + rate * duration)
    assert np.mean(att) == pytest.approx(1 / (1 + 10.0 * 0.05), abs=0.03)  # ~1300 cycles


def test_a_paused_lapse_holds_the_decision_variable():
    # lapse_noise = 0: while looking away nothing is sampled, so x does not move at all (the
    # bound is fixed and wide, so no decision ends the run); while attending it diffuses
    drift = DriftAttentionGated(lapse_rate=2.0, lapse_duration=0.5, lapse_noise=0.0)
    model = DecisionModel(drift=drift, bound=BoundFixed(50.0), ndt=NdtFixed(0.0))
    proc = DecisionProcess(model, np.random.default_rng(2))
    ev = GapEvidence(tta=12.0, distance=150.0, gap_id="car")
    held = moved = 0
    for i in range(20_000):
        x0 = proc.x
        proc.step(i * 0.001, 0.001, ev)
        if not proc.attending:  # the step was taken in a lapse
            assert proc.x == x0
            held += 1
        else:
            moved += proc.x != x0
    assert held > 5000 and moved > 5000
    # with the noise continuing (lapse_noise = 1), a lapse still moves x
    drift1 = DriftAttentionGated(lapse_rate=2.0, lapse_duration=0.5, lapse_noise=1.0)
    proc = DecisionProcess(
        DecisionModel(drift=drift1, bound=BoundFixed(50.0)), np.random.default_rng(2)
    )
    changed = 0
    for i in range(2000):
        x0 = proc.x
        proc.step(i * 0.001, 0.001, ev)
        changed += (not proc.attending) and proc.x != x0
    assert changed > 100


def test_decisions_start_in_a_lapse_with_the_given_probability():
    drift = DriftAttentionGated(lapse_rate=0.5, lapse_duration=1.6, start_lapsed=0.3)
    model = DecisionModel(drift=drift)
    rng = np.random.default_rng(9)
    n = 4000
    lapsed = sum(not DecisionProcess(model, rng).attending for _ in range(n))
    assert lapsed / n == pytest.approx(0.3, abs=3 * math.sqrt(0.3 * 0.7 / n))
    # the batched simulator and the grid solver start from the same split: see the Monte
    # Carlo agreement of the distracted phenotype (tests/cognition/test_cognition_fokker_planck.py)
    assert DecisionProcess(DecisionModel(), rng).attending  # no lapses: always attending
