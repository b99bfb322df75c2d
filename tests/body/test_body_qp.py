"""The activation QP: KKT conditions and agreement with scipy; the infeasibility fallback."""

import numpy as np
import pytest
from scipy.optimize import lsq_linear, minimize

from drivermodel.body.qp import ActivationQP


def _instance(rng: np.random.Generator, n: int = 18, m: int = 4):
    A = rng.normal(0.0, 20.0, (m, n))  # [N m] per unit activation, like R K_f
    a_feasible = rng.uniform(0.05, 0.6, n)
    return A, A @ a_feasible


def _slsqp(
    A: np.ndarray, b: np.ndarray, W: np.ndarray, lo: float, hi: float, x0: float
) -> np.ndarray:
    """The QP by scipy's SLSQP: min x^T W x, A x = b, lo <= x <= hi (an independent solver)."""
    n = A.shape[1]
    ref = minimize(
        lambda x: x @ (W * x),
        np.full(n, x0),
        jac=lambda x: 2 * W * x,
        constraints=[{"type": "eq", "fun": lambda x: A @ x - b, "jac": lambda x: A}],
        bounds=[(lo, hi)] * n,
        method="SLSQP",
        options={"ftol": 1e-14, "maxiter": 500},
    )
    assert ref.success
    return ref.x


def _box_reference(A: np.ndarray, b: np.ndarray, lo: float, hi: float) -> np.ndarray:
    return _slsqp(A, b, np.ones(A.shape[1]), lo, hi, x0=0.5)


@pytest.mark.parametrize("seed", range(6))
@pytest.mark.parametrize("weighted", [False, True])
def test_qp_kkt_and_scipy_agree(seed: int, weighted: bool) -> None:
    rng = np.random.default_rng(seed)
    A, b = _instance(rng)
    w = rng.uniform(0.5, 2.0, A.shape[1]) if weighted else None
    qp = ActivationQP(A.shape[1], A.shape[0], w)
    a = qp.solve(A, b).copy()
    assert not qp.fallback
    W = qp.weights
    # primal feasibility
    np.testing.assert_allclose(A @ a, b, atol=1e-6)
    assert np.all(a >= -1e-9) and np.all(a <= 1 + 1e-9)
    # stationarity: 2 W a + A^T lam = z_lo - z_hi with z >= 0 only on active bounds
    free = (a > 1e-6) & (a < 1 - 1e-6)
    lam, *_ = np.linalg.lstsq(A[:, free].T, -2 * W[free] * a[free], rcond=None)
    grad = 2 * W * a + A.T @ lam
    np.testing.assert_allclose(grad[free], 0.0, atol=1e-5)
    assert np.all(grad[a <= 1e-6] >= -1e-5)  # lower bound multipliers >= 0
    assert np.all(grad[a >= 1 - 1e-6] <= 1e-5)
    # independent solver
    np.testing.assert_allclose(a, _slsqp(A, b, W, 0.0, 1.0, x0=0.3), atol=1e-5)


def test_infeasible_target_uses_flagged_least_squares_fallback() -> None:
    rng = np.random.default_rng(7)
    A, _ = _instance(rng)
    b = A @ np.full(A.shape[1], 1.0) * 3.0  # needs activations of 3: infeasible
    qp = ActivationQP(A.shape[1], A.shape[0])
    a = qp.solve(A, b)
    assert qp.fallback and "fallback" in qp.status
    assert qp.residual > 1.0
    ref = lsq_linear(A, b, bounds=(0, 1), tol=1e-12)
    assert np.linalg.norm(A @ a - b) == pytest.approx(np.linalg.norm(A @ ref.x - b), rel=1e-4)
    # and a feasible problem afterwards clears the flag
    A2, b2 = _instance(rng)
    qp.solve(A2, b2)
    assert not qp.fallback


@pytest.mark.parametrize("two_hands", [False, True])
def test_qp_tolerance_on_a_wheel_turn_against_a_tight_solve(two_hands: bool) -> None:
    # The QPs a 1 s wheel turn poses, solved at the body's tolerances and again with piqp at
    # 1e-11 and piqp's default fraction to the boundary: the activations agree within 1e-6
    # (the tolerance is chosen for this; see ActivationQP._new_solver).
    import piqp

    from drivermodel.body import Body, BodyParams
    from drivermodel.body.trajectory import quintic

    body = Body(BodyParams(two_hands=two_hands))
    posed: list[tuple[np.ndarray, np.ndarray]] = []
    solve = body.qp.solve

    def record(A: np.ndarray, b: np.ndarray) -> np.ndarray:
        posed.append((A.copy(), b.copy()))
        return solve(A, b)

    body.qp.solve = record
    f = quintic(0.0, 1.0, 0.0, 1.0)
    got = []
    for i in range(1000):
        if i % 10 == 0:
            body.set_wheel_target(*f(body.time))
            body.control(0.0)
            got.append(body.a_tilde.copy())
        body.step(1e-3, 0.0)
    assert len(posed) == len(got) == 100
    tight = ActivationQP(body.qp.n, body.qp.m, body.qp.weights, body.params.min_activation)
    st = tight._solver.settings
    st.eps_abs = st.eps_duality_gap_abs = 1e-11
    st.eps_rel = st.eps_duality_gap_rel = 1e-12
    st.tau = piqp.DenseSolver().settings.tau
    ref = [tight.solve(A, b).copy() for A, b in posed]
    assert not tight.fallback
    err = np.abs(np.array(got) - np.array(ref)).max()
    assert err < 1e-6, err


def test_upper_bounds_by_screening_give_the_box_optimum() -> None:
    # The QP is first solved without a <= 1; when that optimum exceeds 1 the full box problem
    # is solved instead, and the next step starts from the box until no bound is near.
    rng = np.random.default_rng(11)
    qp = ActivationQP(8, 2)
    saturated = None
    for _ in range(200):  # a feasible instance whose bound-free optimum exceeds 1
        A = rng.normal(0.0, 20.0, (2, 8))
        b = A @ np.where(rng.random(8) < 0.25, 1.0, rng.uniform(0.0, 0.5, 8))
        free = _box_reference(A, b, 0.0, np.inf)
        if free.max() > 1.05:
            saturated = (A, b)
            break
    assert saturated is not None
    A, b = saturated
    a = qp.solve(A, b).copy()
    assert qp.path == "box" and not qp.fallback
    np.testing.assert_allclose(a, _box_reference(A, b, 0.0, 1.0), atol=1e-5)
    assert a.max() == pytest.approx(1.0, abs=1e-6)  # an upper bound is active
    np.testing.assert_allclose(A @ a, b, atol=1e-6)
    # the next step goes straight to the box, then back to the bound-free problem
    qp.solve(A, b)
    assert qp.path == "box"
    A2, b2 = _instance(rng, n=8, m=2)
    b2 = b2 * 0.2  # small activations: no bound near
    a2 = qp.solve(A2, b2).copy()
    assert qp.path == "box" and a2.max() < 1.0 - 1e-3
    a3 = qp.solve(A2, b2).copy()
    assert qp.path == "relaxed"
    np.testing.assert_allclose(a3, a2, atol=2e-6)  # two solves, each within 1e-6
    np.testing.assert_allclose(a3, _box_reference(A2, b2, 0.0, 1.0), atol=1e-5)
