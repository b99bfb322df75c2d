"""The grid solver and predict_gap_acceptance: against closed forms, Monte Carlo and pyddm."""

import numpy as np
import pytest

from drivermodel.cognition import (
    BoundCollapsingLinear,
    BoundFixed,
    DecisionModel,
    DriftConstant,
    DriftGap,
    NdtFixed,
    StartFixed,
    error_rate,
    fpt_cdf,
    get_phenotype,
    predict_gap_acceptance,
    simulate_gap_trials,
    solve_fpt,
)


@pytest.mark.parametrize("A,z,x0", [(0.8, 1.0, 0.3), (-1.2, 0.6, -0.1), (0.0, 0.8, 0.4)])
def test_constant_drift_matches_exact_cdf_and_converges(A, z, x0):
    model = DecisionModel(
        drift=DriftConstant(A), bound=BoundFixed(z), start=StartFixed(x0), ndt=NdtFixed(0.0)
    )
    errs = []
    for dt, cells in [(0.01, 50), (0.005, 100), (0.0025, 200)]:
        sol = solve_fpt(model, [5.0], [100.0], t_max=8.0, dt=dt, n_cells=cells)
        F_up = np.cumsum(sol.p_up[0])
        F_lo = np.cumsum(sol.p_low[0])
        exact_up = fpt_cdf(sol.t[1:], A, z, 1.0, x0, "upper")
        exact_lo = fpt_cdf(sol.t[1:], A, z, 1.0, x0, "lower")
        errs.append(max(np.abs(F_up - exact_up).max(), np.abs(F_lo - exact_lo).max()))
        assert F_lo[-1] == pytest.approx(error_rate(A, z, 1.0, x0), abs=5e-4)
        # probability is conserved exactly: absorbed + remaining = 1 (undecided >= 0)
        assert sol.undecided[0] > -1e-12
    assert errs[0] < 5e-3
    assert errs[2] < errs[1] < errs[0]  # converges with the grid
    assert errs[2] < errs[0] / 3  # 4x finer grid: at least 3x smaller error


def _mc_check(pred, res, i, n, rng):
    p = pred.p_go.ravel()[i]
    go = res.go
    assert abs(go.mean() - p) < 3 * np.sqrt(p * (1 - p) / n)
    rt = res.rt[go]
    se = rt.std() / np.sqrt(go.sum())
    assert abs(rt.mean() - pred.rt_mean.ravel()[i]) < 3 * se + 2e-3
    # quantiles within 0.01 s, or 3 bootstrap sd of their sampling distribution where that is
    # wider: the distracted driver's 3 s glances away give its go RTs a long tail (at 100 000
    # trials and p(go) = 0.05 the 0.9 quantile's sampling sd is ~0.01 s; 400 000 trials with
    # three seeds gave errors of -0.016, +0.008, +0.017 s there, none at the lower quantiles)
    levels = pred.quantile_levels
    boot = [np.quantile(rng.choice(rt, rt.size), levels) for _ in range(100)]
    tol = np.maximum(0.01, 3 * np.std(boot, axis=0))
    assert np.all(np.abs(np.quantile(rt, levels) - pred.rt_quantiles.reshape(-1, 9)[i]) < tol)


@pytest.mark.parametrize("name", ["neutral", "aggressive", "distracted"])
def test_predict_gap_acceptance_matches_monte_carlo(name):
    tta = np.array([4.0, 6.0])
    dist = np.array([90.0, 150.0])
    pred = predict_gap_acceptance(name, tta, dist)
    model = get_phenotype(name).model
    n = 100_000
    for i in range(2):
        # dt = 2 ms: at 5 ms the simulation's own time discretisation biased the upper RT
        # quantiles of the distracted driver (then 1.6 s glances away) by ~0.013 s
        rng = np.random.default_rng(10 + i)
        res = simulate_gap_trials(model, tta[i], dist[i], n, rng, dt=0.002)
        _mc_check(pred, res, i, n, rng)


@pytest.mark.parametrize("lapse_noise", [0.0, 0.5])
def test_grid_solver_matches_monte_carlo_with_scaled_lapse_noise(lapse_noise):
    # a lapse scales the noise (0: the accumulation pauses), and decisions may start in one
    tta = np.array([4.0, 6.0])
    dist = np.array([90.0, 150.0])
    ph = get_phenotype("distracted", lapse_noise=lapse_noise, start_lapsed=0.3)
    pred = predict_gap_acceptance(ph, tta, dist)
    n = 100_000
    for i in range(2):
        rng = np.random.default_rng(20 + i)
        res = simulate_gap_trials(ph.model, tta[i], dist[i], n, rng, dt=0.002)
        p = pred.p_go.ravel()[i]
        assert abs(res.go.mean() - p) < 3 * np.sqrt(p * (1 - p) / n)
        rt = res.rt[res.go]
        assert abs(rt.mean() - pred.rt_mean.ravel()[i]) < 3 * rt.std() / np.sqrt(rt.size) + 2e-3
        # the glances away give the RTs a long tail: each quantile within 3 bootstrap sd of
        # its sampling distribution (at least 0.01 s)
        levels = pred.quantile_levels
        boot = [np.quantile(rng.choice(rt, rt.size), levels) for _ in range(100)]
        tol = np.maximum(0.01, 3 * np.std(boot, axis=0))
        assert np.all(np.abs(np.quantile(rt, levels) - pred.rt_quantiles.reshape(-1, 9)[i]) < tol)


def test_predict_is_vectorised_over_conditions():
    tta = np.array([4.0, 5.0, 6.0])[:, None]
    dist = np.array([90.0, 120.0, 150.0])[None, :]
    pred = predict_gap_acceptance("neutral", tta, dist)
    assert pred.p_go.shape == (3, 3) and pred.rt_quantiles.shape == (3, 3, 9)
    single = predict_gap_acceptance("neutral", 5.0, 120.0)
    assert single.p_go == pytest.approx(pred.p_go[1, 1], rel=1e-12)
    # larger gaps are accepted more often
    assert np.all(np.diff(pred.p_go, axis=0) > 0) and np.all(np.diff(pred.p_go, axis=1) > 0)
    assert np.all(np.diff(pred.rt_quantiles, axis=-1) > 0)
    # deterministic
    again = predict_gap_acceptance("neutral", tta, dist)
    np.testing.assert_array_equal(pred.p_go, again.p_go)


# ---- pyddm (test-only dependency) on time-varying drift and collapsing bounds -----------------
pyddm = pytest.importorskip("pyddm")

from _pyddm_reference import zgonnikov_components  # noqa: E402

_DriftZ, _BoundZ = zgonnikov_components()


def _pyddm_cdfs(bound, drift, tta, d, dt):
    m = pyddm.Model(
        drift=drift,
        bound=bound,
        noise=pyddm.NoiseConstant(noise=1.0),
        IC=pyddm.ICPointSourceCenter(),
        overlay=pyddm.OverlayNone(),
        dx=dt,
        dt=dt,
        T_dur=2.5,
    )
    s = m.solve(conditions={"tta": tta, "d": d})
    # pyddm's pdf[i] is the density at t = i dt; integrate by the trapezoid rule
    up, lo = s.pdf("correct"), s.pdf("error")
    cum = lambda f: np.concatenate([[0.0], np.cumsum((f[1:] + f[:-1]) / 2) * dt])  # noqa: E731
    return np.arange(len(up)) * dt, cum(up), cum(lo)


def _max_cdf_diff(sol, t_p, up_p, lo_p):
    up = np.concatenate([[0.0], np.cumsum(sol.p_up[0])])
    lo = np.concatenate([[0.0], np.cumsum(sol.p_low[0])])
    return max(
        np.abs(np.interp(t_p, sol.t, up) - up_p).max(),
        np.abs(np.interp(t_p, sol.t, lo) - lo_p).max(),
    ), up[-1] - up_p[-1]


@pytest.mark.parametrize("tta,d", [(4.0, 90.0), (6.0, 150.0)])
def test_agrees_with_pyddm_zgonnikov_model(tta, d):
    # pyddm's (first-order) discretisation error dominates the difference: it halves with
    # pyddm's grid, so the two converge to the same first-passage distributions
    ours = DecisionModel(ndt=NdtFixed(0.0))  # the published drift and collapsing bounds
    sol = solve_fpt(ours, [tta], [d], t_max=2.5, dt=0.002, n_cells=200)
    diffs = []
    for dt in (0.002, 0.001):
        pyd = _pyddm_cdfs(
            _BoundZ(b0=0.9, k=0.29, tc=4.15),
            _DriftZ(alpha=1.14, beta=0.042, theta=9.89),
            tta,
            d,
            dt,
        )
        diff, final = _max_cdf_diff(sol, *pyd)
        assert abs(final) < 1e-3
        diffs.append(diff)
    assert diffs[1] < 8e-3
    assert diffs[1] < 0.65 * diffs[0] or diffs[1] < 1e-3


def test_agrees_with_pyddm_linear_collapse_and_time_varying_drift():
    ours = DecisionModel(
        drift=DriftGap(alpha=0.8, beta=0.0, theta=3.0),  # A(t) = 0.8 (5 - t - 3): falls with t
        bound=BoundCollapsingLinear(b0=1.2, rate=0.3, b_min=0.05),
        ndt=NdtFixed(0.0),
    )
    pyd = _pyddm_cdfs(
        pyddm.BoundCollapsingLinear(B=1.2, t=0.3),
        _DriftZ(alpha=0.8, beta=0.0, theta=3.0),
        5.0,
        100.0,
        0.001,
    )
    sol = solve_fpt(ours, [5.0], [100.0], t_max=2.5, dt=0.002, n_cells=200)
    diff, final = _max_cdf_diff(sol, *pyd)
    assert diff < 5e-3 and abs(final) < 1e-3


def test_strong_drift_is_refined_and_stays_a_probability():
    # 15 cells per second of drift: the default step would cross ~5 cells per step
    model = DecisionModel(drift=DriftConstant(15.0), bound=BoundFixed(0.8), ndt=NdtFixed(0.0))
    sol = solve_fpt(model, [5.0], [100.0], t_max=2.0)
    assert sol.p_up.min() >= -1e-7 and sol.p_low.min() >= -1e-7
    assert sol.p_up.sum() == pytest.approx(1 - error_rate(15.0, 0.8, 1.0, 0.0), abs=1e-6)
    exact = fpt_cdf(sol.t[1:], 15.0, 0.8, 1.0, 0.0, "upper")
    # a steep CDF (sd of the decision time ~15 ms): 0.02 here is a timing error below 1 ms
    assert np.abs(np.cumsum(sol.p_up[0]) - exact).max() < 0.02
    pred = predict_gap_acceptance(get_phenotype("neutral", alpha=5.0), [12.0, 4.0], [300.0, 60.0])
    assert np.all((pred.p_go >= 0) & (pred.p_go <= 1 + 1e-12))
    assert np.all(pred.rt_mass >= 0)


@pytest.mark.parametrize("name", ["neutral", "aggressive", "conservative"])
def test_compiled_time_loop_equals_the_lapack_loop(name, monkeypatch):
    """The numba time loop (Thomas algorithm, rows built in the loop) solves the same BDF2
    systems as LAPACK's gtsv (with pivoting): the same first-passage masses to round-off."""
    import drivermodel.cognition.fokker_planck as fp

    if not fp.HAVE_NUMBA:
        pytest.skip("numba not available: only the LAPACK loop runs")
    tta = np.repeat([4.0, 5.0, 6.0], 3)
    dist = np.tile([90.0, 120.0, 150.0], 3)
    model = get_phenotype(name).model
    fast = solve_fpt(model, tta, dist)
    monkeypatch.setattr(fp, "HAVE_NUMBA", False)
    ref = solve_fpt(model, tta, dist)
    np.testing.assert_allclose(fast.p_up, ref.p_up, rtol=0, atol=1e-13)
    np.testing.assert_allclose(fast.p_low, ref.p_low, rtol=0, atol=1e-13)
    assert ref.p_up.sum() > 1.0  # a real comparison: go mass in several conditions
