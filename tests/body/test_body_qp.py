"""The activation QP: KKT conditions and agreement with scipy; the infeasibility fallback; the
compiled dual Newton solver against piqp (the reference) on random and recorded problems."""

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


def _tight_piqp(n: int, m: int, w: np.ndarray | None = None, a_min: float = 0.0) -> ActivationQP:
    """piqp at 1e-12 (and piqp's default fraction to the boundary): the reference optimum."""
    import piqp

    qp = ActivationQP(n, m, w, a_min, solver="piqp")
    for solver in (qp._solver, qp._box):
        st = solver.settings
        st.eps_abs = st.eps_duality_gap_abs = 1e-12
        st.eps_rel = st.eps_duality_gap_rel = 1e-13
        st.tau = piqp.DenseSolver().settings.tau
    return qp


def _polished(A: np.ndarray, b: np.ndarray, w: np.ndarray, a_min: float, a: np.ndarray):
    """The exact optimum on the active set of an approximate solution ``a`` (piqp's): the
    muscles within 1e-6 of a bound held there, the rest from the equality-constrained KKT
    system, a_F = D A_F^T lam with (A_F D A_F^T) lam = b - A_B a_B, D = 1 / (2 w)."""
    at_lo, at_hi = a < a_min + 1e-6, a > 1.0 - 1e-6
    free = ~(at_lo | at_hi)
    out = np.where(at_hi, 1.0, a_min)
    d = 1.0 / (2.0 * w[free])
    rhs = b - A[:, ~free] @ out[~free]
    lam = np.linalg.solve((A[:, free] * d) @ A[:, free].T, rhs)
    out[free] = d * (A[:, free].T @ lam)
    return out


@pytest.mark.parametrize("solver", ["dual_newton", "piqp"])
@pytest.mark.parametrize("seed", range(6))
@pytest.mark.parametrize("weighted", [False, True])
def test_qp_kkt_and_scipy_agree(seed: int, weighted: bool, solver: str) -> None:
    rng = np.random.default_rng(seed)
    A, b = _instance(rng)
    w = rng.uniform(0.5, 2.0, A.shape[1]) if weighted else None
    qp = ActivationQP(A.shape[1], A.shape[0], w, solver=solver)
    a = qp.solve(A, b).copy()
    assert not qp.fallback
    assert qp.path == ("dual_newton" if solver == "dual_newton" else "relaxed")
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


@pytest.mark.parametrize("solver", ["dual_newton", "piqp"])
def test_infeasible_target_uses_flagged_least_squares_fallback(solver: str) -> None:
    rng = np.random.default_rng(7)
    A, _ = _instance(rng)
    b = A @ np.full(A.shape[1], 1.0) * 3.0  # needs activations of 3: infeasible
    qp = ActivationQP(A.shape[1], A.shape[0], solver=solver)
    a = qp.solve(A, b)
    assert qp.fallback and "fallback" in qp.status and qp.path == "fallback"
    assert qp.residual > 1.0
    ref = lsq_linear(A, b, bounds=(0, 1), tol=1e-12)
    assert np.linalg.norm(A @ a - b) == pytest.approx(np.linalg.norm(A @ ref.x - b), rel=1e-4)
    # and a feasible problem afterwards clears the flag
    A2, b2 = _instance(rng)
    qp.solve(A2, b2)
    assert not qp.fallback
    assert qp.path == ("dual_newton" if solver == "dual_newton" else "box")  # piqp: box next


@pytest.mark.parametrize("a_min", [0.0, 0.01])
@pytest.mark.parametrize("shape", [(9, 2), (18, 4)])
def test_dual_newton_equals_piqp_on_random_problems(shape: tuple[int, int], a_min: float) -> None:
    # Random feasible problems, a third of the muscles at full activation in the point that
    # makes them feasible (so upper bounds are active), weighted and not, solved in sequence
    # (each warm-started from the last): every one certified by the dual Newton method, and
    # equal to piqp's tight optimum within 1e-8 (the tight solve's own accuracy: measured
    # 3.3e-9 at worst) and, within 1e-11 (round-off), to the exact optimum on piqp's active set.
    n, m = shape
    rng = np.random.default_rng(n + int(100 * a_min))
    qp = ActivationQP(n, m, None, a_min)
    qpw = ActivationQP(n, m, rng.uniform(0.5, 2.0, n), a_min)
    worst, worst_exact, upper = 0.0, 0.0, 0
    for _ in range(60):
        A = rng.normal(0.0, 20.0, (m, n))
        b = A @ np.where(rng.random(n) < 0.33, 1.0, rng.uniform(a_min + 0.01, 0.6, n))
        for q in (qp, qpw):
            a = q.solve(A, b).copy()
            assert q.path == "dual_newton" and not q.fallback
            ref = _tight_piqp(n, m, q.weights, a_min).solve(A, b)
            worst = max(worst, float(np.abs(a - ref).max()))
            exact = _polished(A, b, q.weights, a_min, ref)
            worst_exact = max(worst_exact, float(np.abs(a - exact).max()))
            upper += int(np.any(a == 1.0))
            assert np.all(a >= a_min) and np.all(a <= 1.0)
            assert np.abs(A @ a - b).max() < 1e-9 * np.abs(A).max()
    assert upper >= 5  # upper bounds were active in some of them
    assert worst < 1e-8, worst
    assert worst_exact < 1e-11, worst_exact


#: [-] activations: piqp at the body's tolerances, and the dual Newton method, against a tight
#: piqp solve, per control law: the per-arm law's 2-4 torque rows; the constrained law's one
#: wheel-acceleration row, whose coefficients (accelerations per activation) spread over more
#: decades, so the tight reference itself is good to ~1e-9 there
QP_TOL = {"cmc": (1e-6, 1e-9), "constrained": (1e-5, 1e-8)}


@pytest.mark.parametrize("law", ["cmc", "constrained"])
@pytest.mark.parametrize("solver", ["dual_newton", "piqp"])
@pytest.mark.parametrize("two_hands", [False, True])
def test_qp_tolerance_on_a_wheel_turn_against_a_tight_solve(
    two_hands: bool, solver: str, law: str
) -> None:
    # The QPs a 1 s wheel turn poses, solved by the body's solver and again with piqp at
    # 1e-12 and piqp's default fraction to the boundary: piqp's activations (at the body's
    # tolerances, see ActivationQP._new_solver) agree within QP_TOL[law][0], the dual Newton
    # method's (exact up to round-off) within QP_TOL[law][1], in 1-2 warm-started steps a solve.
    from drivermodel.body import Body, BodyParams
    from drivermodel.body.trajectory import quintic

    body = Body(BodyParams(two_hands=two_hands, qp_solver=solver, control_law=law))
    posed: list[tuple[np.ndarray, np.ndarray]] = []
    solve = body.qp.solve

    def record(A: np.ndarray, b: np.ndarray) -> np.ndarray:
        posed.append((A.copy(), b.copy()))
        return solve(A, b)

    body.qp.solve = record
    f = quintic(0.0, 1.0, 0.0, 1.0)
    got, steps = [], []
    for i in range(1000):
        if i % 10 == 0:
            body.set_wheel_target(*f(body.time))
            body.control(0.0)
            got.append(body.a_tilde.copy())
            steps.append(body.qp.iterations)
        body.step(1e-3, 0.0)
    assert len(posed) == len(got) == 100
    tight = _tight_piqp(body.qp.n, body.qp.m, body.qp.weights, body.params.min_activation)
    ref = [tight.solve(A, b).copy() for A, b in posed]
    assert not tight.fallback
    err = np.abs(np.array(got) - np.array(ref)).max()
    assert err < QP_TOL[law][0 if solver == "piqp" else 1], err
    if solver == "dual_newton":
        assert body.qp.path == "dual_newton"
        assert np.mean(steps[1:]) <= 2.0, steps


def test_upper_bounds_by_screening_give_the_box_optimum() -> None:
    # The QP is first solved without a <= 1; when that optimum exceeds 1 the full box problem
    # is solved instead, and the next step starts from the box until no bound is near.
    rng = np.random.default_rng(11)
    qp = ActivationQP(8, 2, solver="piqp")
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
