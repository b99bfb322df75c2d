"""Components: reduces-to checks and parameter validation."""

import numpy as np
import pytest
from pydantic import ValidationError

from drivermodel.cognition import (
    BoundCollapsingLinear,
    BoundCollapsingTTA,
    BoundFixed,
    DecisionModel,
    DecisionProcess,
    DriftAttentionGated,
    DriftConstant,
    DriftGap,
    GapEvidence,
    NdtFixed,
    NdtGaussian,
    StartBiased,
    StartFixed,
    StartVariable,
    solve_fpt,
)


def test_collapsing_tta_with_k0_is_fixed_bound():
    col = BoundCollapsingTTA(b0=1.4, k=0.0, tta_crit=4.0)
    fix = BoundFixed(b=0.7)
    for tta in [0.5, 4.0, 9.0, np.inf]:
        assert col.height(0.3, tta) == fix.height(0.3, tta)
    tta = np.array([1.0, 3.0, 7.0])
    np.testing.assert_array_equal(col.height_array(0.2, tta), fix.height_array(0.2, tta))
    base = dict(drift=DriftGap(), ndt=NdtFixed(0.0))
    a = solve_fpt(DecisionModel(bound=col, **base), [4.0, 6.0], [90.0, 150.0])
    b = solve_fpt(DecisionModel(bound=fix, **base), [4.0, 6.0], [90.0, 150.0])
    np.testing.assert_allclose(a.p_up, b.p_up, rtol=1e-12, atol=1e-15)


def test_collapsing_linear_with_rate0_is_fixed_bound():
    assert BoundCollapsingLinear(b0=0.8, rate=0.0).height(3.0, 2.0) == BoundFixed(0.8).height(
        3.0, 2.0
    )


def test_gap_drift_with_constant_tta_is_constant_drift():
    gap = DriftGap(alpha=1.3, beta=0.05, theta=9.0)
    ev = GapEvidence(tta=5.0, distance=110.0, gap_id="car1")
    const = DriftConstant(drift=1.3 * (5.0 + 0.05 * 110.0 - 9.0))
    assert gap.rate(0.7, ev) == pytest.approx(const.rate(0.7, ev), rel=1e-15)
    runs = []
    for drift in (gap, const):
        proc = DecisionProcess(
            DecisionModel(drift=drift, bound=BoundFixed(1.0)), np.random.default_rng(3)
        )
        xs = []
        for i in range(400):
            proc.step(i * 0.005, 0.005, ev)
            xs.append(proc.x)
        runs.append(np.array(xs))
    np.testing.assert_allclose(runs[0], runs[1], rtol=1e-12, atol=1e-12)


def test_gap_drift_saturates_without_road_user_and_right_of_way_adds_gap():
    gap = DriftGap(alpha=1.0, beta=0.04, theta=10.0, gap_cap=20.0, row_gap=2.0)
    assert gap.rate(0, GapEvidence(np.inf, np.inf)) == pytest.approx(10.0)
    ev = GapEvidence(3.0, 50.0)
    row = GapEvidence(3.0, 50.0, right_of_way=True)
    assert gap.rate(0, row) - gap.rate(0, ev) == pytest.approx(2.0)


@pytest.mark.parametrize("drift", [DriftGap(), DriftAttentionGated(), DriftConstant(0.7)])
def test_rate_and_rate_array_are_one_formula_right_of_way_included(drift):
    """Issue 16: the per-step rate and the array form (grid solver, fitting) agree, row_gap too."""
    tta = np.array([0.5, 3.0, 7.5, 30.0, np.inf])
    dist = np.array([5.0, 50.0, 120.0, 400.0, np.inf])
    for row in (False, True):
        arr = drift.rate_array(0.2, tta, dist, row)
        evs = [GapEvidence(a, d, right_of_way=row) for a, d in zip(tta, dist, strict=True)]
        one = [drift.rate(0.2, ev) for ev in evs]
        np.testing.assert_array_equal(arr, one)
    # per condition, and through the grid solver: the right of way adds row_gap to the gap
    mixed = drift.rate_array(0.0, tta[:2], dist[:2], np.array([False, True]))
    assert mixed[0] == drift.rate(0.0, GapEvidence(tta[0], dist[0]))
    assert mixed[1] == drift.rate(0.0, GapEvidence(tta[1], dist[1], right_of_way=True))
    m = DecisionModel(drift=drift)
    a = solve_fpt(m, [5.0, 5.0], [120.0, 120.0], right_of_way=[False, True])
    b = solve_fpt(m, [5.0], [120.0])
    np.testing.assert_array_equal(a.p_up[0], b.p_up[0])
    if isinstance(drift, DriftGap):  # the credited gap makes "go" more likely
        assert a.p_up[1].sum() > a.p_up[0].sum() + 0.05
    else:
        np.testing.assert_array_equal(a.p_up[1], a.p_up[0])


def test_attention_gated_without_lapses_equals_gap_drift():
    gated = DriftAttentionGated(lapse_rate=0.0)
    ev = GapEvidence(5.0, 120.0)
    assert gated.rate(0.1, ev) == DriftGap().rate(0.1, ev)
    a = solve_fpt(DecisionModel(drift=gated), [5.0], [120.0])
    b = solve_fpt(DecisionModel(drift=DriftGap()), [5.0], [120.0])
    np.testing.assert_allclose(a.p_up, b.p_up, atol=1e-15)


def test_start_points():
    rng = np.random.default_rng(0)
    assert StartFixed(0.2).sample(rng, 1.0) == 0.2
    assert StartBiased(0.3).sample(rng, 0.5) == pytest.approx(0.15)
    s = StartVariable(bias=0.1, width=0.4).sample_array(rng, np.full(10000, 2.0))
    assert s.min() >= 2.0 * (0.1 - 0.2) and s.max() <= 2.0 * (0.1 + 0.2)
    assert s.mean() == pytest.approx(0.2, abs=0.01)


def test_ndt_kernels_sum_to_one_with_right_mean():
    dt = 0.01
    for ndt, mean in [(NdtFixed(0.333), 0.333), (NdtGaussian(0.365, 0.057), 0.365)]:
        k = ndt.kernel(dt, 300)
        assert k.sum() == pytest.approx(1.0, abs=1e-12)
        assert (k * np.arange(300) * dt).sum() == pytest.approx(mean, abs=1e-9)


@pytest.mark.parametrize(
    "make",
    [
        lambda: BoundFixed(b=0.0),
        lambda: BoundCollapsingTTA(k=-1.0),
        lambda: NdtGaussian(sigma=0.0),
        lambda: StartBiased(bias=1.0),
        lambda: DriftAttentionGated(lapse_duration=0.0),
        lambda: DriftAttentionGated(lapse_noise=1.5),
        lambda: DriftAttentionGated(start_lapsed=-0.1),
        lambda: DriftGap(alpha=float("nan")),
        lambda: DriftGap(gap_cap=0.0),
        lambda: NdtFixed(t_nd=float("inf")),
        lambda: BoundCollapsingLinear(b0=1.0, b_min=1.5),
        lambda: StartVariable(bias=0.95, width=0.2),
        lambda: StartVariable(width=2.0),
    ],
)
def test_invalid_parameters_rejected(make):
    with pytest.raises(ValidationError):
        make()


def test_edge_values_accepted():
    assert DriftGap(gap_cap=float("inf")).gap_cap == float("inf")  # no saturation
    assert BoundCollapsingLinear(b0=1.0, b_min=1.0).b_min == 1.0
    assert StartVariable(bias=0.5, width=0.9).width == 0.9
    assert DriftAttentionGated(lapse_noise=0.0, start_lapsed=1.0).lapse_noise == 0.0


def test_select_gap_takes_the_first_arriving_conflicting_road_user():
    from drivermodel.cognition import select_gap

    ev = select_gap([("a", 6.0, 120.0), ("b", 3.5, 70.0), ("gone", -1.0, -20.0)], right_of_way=True)
    assert ev == GapEvidence(tta=3.5, distance=70.0, right_of_way=True, gap_id="b")
    none = select_gap([("stopped", float("inf"), 30.0)])
    assert none.tta == np.inf and none.gap_id is None
