"""Static optimisation of activations (eq 28, 31-32): piqp's dense interior-point solver, and a
compiled dual Newton method checked against it.

    min_a  sum_i w_i a_i^2   s.t.  a_min <= a <= 1,   A a = b,   A = R K_f,  b = tau_des - R f_p

(a_min: the muscles' minimum activation, 0 by default; with a_min > 0 the floor's force is
accounted for instead of appearing as an unmodelled torque.)

w_i = 1, or muscle volume (proportional to F_max l_opt) normalised to mean 1. The solvers are
set up once and updated in place each control step (``update`` keeps their allocations and,
with ``preconditioner_reuse_on_update``, their scaling; piqp is an interior-point method, so it
has no primal-dual warm start beyond this).

Upper bounds by screening (exact). While driving, the upper bounds are rarely active (peak
activations ~0.3 with one hand), and each costs piqp work in every iteration. So the QP is
first solved without them (a >= a_min only: 3.2 instead of 4.2 iterations on a wheel turn's
QPs). If that optimum has every a <= 1, it is feasible for the full problem and therefore its
optimum (a convex problem whose relaxation's optimum is feasible); otherwise, or if the
relaxed solve fails, the full box problem is solved. After a solve in which an upper bound is
active (a > 1 - ``BOX_MARGIN``), the next step goes straight to the full problem, until the
activations drop below that margin again, so saturation does not cost two solves per step.
``path`` says which problem gave the answer.

Solvers (``solver``; the body's ``qp_solver``):

- ``"piqp"``: the reference. piqp (dense, interior point) at the tolerances below, with the
  screening of the upper bounds; the activations are within ~1e-7 of the exact optimum.
- ``"dual_newton"`` (default): the same QP solved exactly by a compiled (numba) semismooth
  Newton method on its dual, ~1-2 us a solve where piqp takes ~30-50 us, which was a sixth
  of the coupled run's time (issue 17). The Hessian is diagonal and the constraints are a box
  and m <= 4 equalities, so for multipliers lam of the equalities the minimiser over the box
  is explicit, a(lam) = clip(A^T lam / (2 w), a_min, 1) (the KKT conditions of the box hold by
  construction), and the concave dual q(lam) = sum w a(lam)^2 - lam^T (A a(lam) - b) has the
  gradient b - A a(lam). Newton steps on it, with the m x m Hessian A_F D A_F^T of the free
  muscles F (D = 1/(2 w)) and an Armijo line search, warm-started from the last step's lam,
  find the free set in 1-2 iterations; on it one step is exact (the dual is quadratic there).
  It stops when ||A a - b|| <= ``NEWTON_TOL`` (rows scaled as for piqp), a certificate of the
  optimum: a(lam) satisfies every other KKT condition by construction. When it does not
  certify an optimum within ``NEWTON_MAX_ITER`` steps (an infeasible target, a degenerate free
  set), the step is handed to the piqp path below, fallback included, so the answer is
  piqp's there. tests/body/test_body_qp.py holds it to piqp's solution (tight settings) within
  1e-9 on random and on a wheel turn's recorded problems, and to the KKT conditions.

Infeasibility fallback (documented, flagged): when muscles saturate and no a in [0, 1]
satisfies A a = b, piqp reports primal infeasibility (or fails to converge). Then a third,
always-feasible problem is solved: least squares on the equality,
    min_a ||A a - b||^2 + eps sum_i w_i a_i^2   s.t.  0 <= a <= 1,
i.e. the closest torque the muscles can produce; ``fallback`` is set and the residual
torque [N m] is reported. Nothing is returned silently wrong.
"""

from __future__ import annotations

import math

import numpy as np
import piqp

from drivermodel._jit import jit
from drivermodel.body.params import QP_SOLVERS
from drivermodel.body.planar import cholesky_solve

FALLBACK_EPS = 1e-6  # [(N m)^2] effort weight in the least-squares fallback, relative
NEWTON_TOL = 1e-12  # [-] ||A a - b||_inf on the scaled rows (activation units) that certifies
NEWTON_MAX_ITER = 30  # Newton steps before the step goes to piqp
BOX_MARGIN = 1e-3  # [-] an activation above 1 - this keeps the next step on the full box
_SOLVED = piqp.PIQP_SOLVED


@jit
def _scale_rows(A, b, A_out, b_out):
    """A_out = D A, b_out = D b with D scaling each row to unit max |coefficient|."""
    for r in range(A.shape[0]):
        m = 0.0
        for c in range(A.shape[1]):
            m = max(m, abs(A[r, c]))
        d = 1.0 / max(m, 1e-12)
        for c in range(A.shape[1]):
            A_out[r, c] = A[r, c] * d
        b_out[r] = b[r] * d


@jit
def _clip_and_residual(x_raw, lo, A, b, x_out, upper):
    """x_out = clip(x_raw, lo, 1); return ||A x_out - b|| [N m].

    With ``upper`` (a solve without the upper bounds) return -1 instead, writing nothing, if
    any x_raw > 1: that optimum is not feasible for the full problem.
    """
    if upper:
        for i in range(x_raw.shape[0]):
            if x_raw[i] > 1.0:
                return -1.0
    for i in range(x_raw.shape[0]):
        x_out[i] = min(max(x_raw[i], lo[i]), 1.0)
    acc = 0.0
    for r in range(A.shape[0]):
        e = -b[r]
        for c in range(A.shape[1]):
            e += A[r, c] * x_out[c]
        acc += e * e
    return math.sqrt(acc)


@jit
def _dual_point(A, b, w, lo, hi, lam, x, free, r):
    """a(lam) = clip(A^T lam / (2 w), lo, hi) into x (``free``: 1 where strictly inside),
    r = A x - b; returns the dual value sum w x^2 - lam . r."""
    m, n = A.shape
    val = 0.0
    for i in range(n):
        y = 0.0
        for k in range(m):
            y += A[k, i] * lam[k]
        y = y / (2.0 * w[i])
        if y <= lo[i]:
            x[i] = lo[i]
            free[i] = 0.0
        elif y >= hi[i]:
            x[i] = hi[i]
            free[i] = 0.0
        else:
            x[i] = y
            free[i] = 1.0
        val += w[i] * x[i] * x[i]
    for k in range(m):
        e = -b[k]
        for i in range(n):
            e += A[k, i] * x[i]
        r[k] = e
        val -= lam[k] * e
    return val


@jit
def _newton_direction(A, w, free, r, h, step):
    """step = H^-1 (-r), H = sum_free A_i A_i^T / (2 w_i) (+ a 1e-10 share of every muscle's
    term, so that H stays positive definite when the free columns do not span); factored in h
    (``planar.cholesky_solve``). Returns False if H is not numerically positive definite."""
    m, n = A.shape
    for k in range(m):
        for j in range(k + 1):
            s = 0.0
            for i in range(n):
                s += A[k, i] * A[j, i] * ((free[i] + 1e-10) / (2.0 * w[i]))
            h[k, j] = s
    for k in range(m):
        step[k] = -r[k]
    return cholesky_solve(h, m, step, step)


@jit
def dual_newton(A, b, w, lo, hi, lam, x, work, tol, max_iter):
    """min sum w x^2, A x = b, lo <= x <= hi by Newton's method on the dual (module docstring).

    lam (m): the equalities' multipliers, warm start in, solution out (0 everywhere: a cold
    start from the all-free solution; a warm start that does not converge is retried cold).
    x (n): the activations out. work: (4, max(n, m)) and (m, m) scratch as ``(vec, h)``.
    Returns the Newton steps taken (>= 0) when max |A x - b| <= tol, else -1 (no certified
    optimum; lam is then reset to 0).
    """
    m = A.shape[0]
    warm = False
    for k in range(m):
        if lam[k] != 0.0:
            warm = True
    if warm:
        it = _newton_from(A, b, w, lo, hi, lam, x, work, tol, max_iter, False)
        if it >= 0:
            return it
    it = _newton_from(A, b, w, lo, hi, lam, x, work, tol, max_iter, True)
    if it < 0:
        for k in range(m):
            lam[k] = 0.0
    return it


@jit
def _newton_from(A, b, w, lo, hi, lam, x, work, tol, max_iter, cold):
    """``dual_newton`` from lam, or (cold) from the all-free solution lam = (A D A^T)^-1 b
    (one Newton step from lam = 0 with every muscle free); -1 if not certified."""
    vec, h = work
    m = A.shape[0]
    free, r = vec[0], vec[1, :m]
    step, trial = vec[2, :m], vec[3, :m]
    if cold:
        for i in range(x.shape[0]):
            free[i] = 1.0
        for k in range(m):
            r[k] = -b[k]
        if not _newton_direction(A, w, free, r, h, step):
            return -1
        for k in range(m):
            lam[k] = step[k]
    val = _dual_point(A, b, w, lo, hi, lam, x, free, r)
    for it in range(max_iter + 1):
        worst = 0.0
        for k in range(m):
            worst = max(worst, abs(r[k]))
        if worst <= tol:
            return it
        if it == max_iter or not _newton_direction(A, w, free, r, h, step):
            return -1
        slope = 0.0  # the dual's directional derivative along the step: -r . step > 0
        for k in range(m):
            slope -= r[k] * step[k]
        t = 1.0
        accepted = False
        for _ in range(40):  # Armijo backtracking on the (concave) dual
            for k in range(m):
                trial[k] = lam[k] + t * step[k]
            # the trial point's x, free and r are scratch until accepted: recomputed below
            v = _dual_point(A, b, w, lo, hi, trial, x, free, r)
            if v >= val + 1e-4 * t * slope:
                accepted = True
                break
            if t == 1.0:  # near the optimum the dual's increase is below its round-off:
                smaller = True  # take the full step if it shrinks the residual
                for k in range(m):
                    smaller = smaller and abs(r[k]) < 0.5 * worst
                if smaller:
                    accepted = True
                    break
            t *= 0.5
        if not accepted:
            return -1
        for k in range(m):
            lam[k] = trial[k]
        val = v
    return -1


@jit
def _solve_dual_newton(A, b, As, bs, w, lo, hi, lam, x, work, tol, max_iter):
    """Scale the rows (``_scale_rows``), solve by ``dual_newton``; return (steps, ||A x - b||
    [N m]) or (-1, -1.0) when no optimum was certified."""
    _scale_rows(A, b, As, bs)
    it = dual_newton(As, bs, w, lo, hi, lam, x, work, tol, max_iter)
    if it < 0:
        return -1, -1.0
    return it, _clip_and_residual(x, lo, A, b, x, False)


class ActivationQP:
    """The per-control-step QP, n activations, m torque equalities."""

    def __init__(
        self,
        n: int,
        m: int,
        weights: np.ndarray | None = None,
        a_min: float = 0.0,
        solver: str = "dual_newton",
    ) -> None:
        if solver not in QP_SOLVERS:
            raise ValueError(f"QP solver {solver!r}: expected one of {QP_SOLVERS}")
        self.n = n
        self.m = m
        self.solver = solver
        w = np.ones(n) if weights is None else np.asarray(weights, float) / np.mean(weights)
        self.weights = w
        self._P = np.asfortranarray(np.diag(2.0 * w))
        self._c = np.zeros(n)
        self._A = np.asfortranarray(np.zeros((m, n)))
        self._b = np.zeros(m)
        self._lo = np.full(n, a_min)
        self._hi = np.ones(n)
        self._no_upper = np.full(n, np.inf)  # piqp ignores infinite bounds
        self._solver = self._new_solver()  # a >= a_min only (screening, see the module doc)
        self._box = self._new_solver()  # a_min <= a <= 1
        self._fb = self._new_solver()
        self._set_up = {"relaxed": False, "box": False, "fallback": False}
        self._box_next = False  # an upper bound was active at the last step
        self.x = np.zeros(n)
        self.fallback = False  # the last solve used the fallback
        self.residual = 0.0  # [N m] ||A a - b|| of the returned a
        self.status = "solved"  # of the last solve: "solved" or "fallback (<piqp status>)"
        self.path = ""  # which problem gave the last answer: "relaxed", "box" or "fallback"
        self._tried_relaxed = False  # the last solve tried the bound-free problem first
        self._lam = np.zeros(m)  # dual Newton: the equalities' multipliers (warm start)
        self._work = (np.zeros((4, max(n, m))), np.zeros((m, m)))
        self._newton_iter = 0  # dual Newton steps of the last solve (-1: handed to piqp)

    @staticmethod
    def _new_solver() -> piqp.DenseSolver:
        s = piqp.DenseSolver()
        s.settings.verbose = False
        # Rows are scaled to unit max coefficient, so the tolerances are in activations. On
        # the QPs of a 1 s wheel turn (Holzbaur's DELT3/PECM1, the fitted biceps paths, paper
        # activation), eps_abs = 2e-9 with a fraction to the boundary tau = 0.999 takes 4.7
        # (one hand) / 5.5 (two hands) iterations on average and the activations stay within
        # 1.1e-7 / 1.0e-7 of a 1e-11 solve; 1e-8 gives 1.7e-6 / 1.1e-6 and 5e-8 (the value for
        # the earlier, stronger shoulder muscles) 5e-6, for 0.2-0.3 iterations less.
        # tests/body/test_body_qp.py holds the turn's activations to 1e-6 of the tight solve.
        s.settings.eps_abs = 2e-9
        s.settings.eps_rel = 2e-10
        s.settings.eps_duality_gap_abs = 2e-9
        s.settings.eps_duality_gap_rel = 2e-10
        s.settings.tau = 0.999
        s.settings.preconditioner_iter = 0  # rows are already scaled
        s.settings.max_iter = 60
        s.settings.preconditioner_reuse_on_update = True
        return s

    def solve(self, A: np.ndarray, b: np.ndarray) -> np.ndarray:
        """Activations for torque equalities A a = b; flags ``fallback`` if infeasible."""
        if self.solver == "dual_newton":
            it, res = _solve_dual_newton(
                A, b, self._A, self._b, self.weights, self._lo, self._hi, self._lam, self.x,
                self._work, NEWTON_TOL, NEWTON_MAX_ITER,
            )  # fmt: skip
            self._newton_iter = it
            if it >= 0:
                self._tried_relaxed = False
                self._accept(res, "dual_newton")
                return self.x
            return self._solve_piqp(A, b)  # no certified optimum: piqp decides (and flags)
        # scale each torque row to unit max coefficient (conditioning; same solution)
        _scale_rows(A, b, self._A, self._b)
        return self._solve_piqp(A, b)

    def _solve_piqp(self, A: np.ndarray, b: np.ndarray) -> np.ndarray:
        """The piqp path (module docstring): screening, the full box, the fallback; on the
        rows already scaled into ``_A``, ``_b``."""
        if not self._box_next:
            solver = self._load("relaxed", self._solver, self._no_upper)
            self._tried_relaxed = True
            if solver.solve() == _SOLVED:
                r = _clip_and_residual(solver.result.x, self._lo, A, b, self.x, True)
                if r >= 0.0:  # every a <= 1: the optimum of the full problem
                    self._accept(r, "relaxed")
                    return self.x
        else:
            self._tried_relaxed = False
        solver = self._load("box", self._box, self._hi)
        status = solver.solve()
        if status == _SOLVED:
            x = solver.result.x
            self._accept(_clip_and_residual(x, self._lo, A, b, self.x, False), "box")
            self._box_next = bool(np.max(x) > 1.0 - BOX_MARGIN)
        else:
            x = self._least_squares(A, b)
            self.residual = _clip_and_residual(x, self._lo, A, b, self.x, False)
            self.fallback = True
            self.status = f"fallback ({status.name})"
            self.path = "fallback"
            self._box_next = True
        return self.x

    @property
    def iterations(self) -> int:
        """Iterations the last solve took (diagnostics): the dual Newton steps when it
        answered, else piqp's over all its attempts."""
        if self.path == "dual_newton":
            return self._newton_iter
        n = self._solver.result.info.iter if self._tried_relaxed else 0
        return n + (self._box.result.info.iter if self.path != "relaxed" else 0)

    def _load(self, key: str, solver: piqp.DenseSolver, x_u: np.ndarray) -> piqp.DenseSolver:
        """Give ``solver`` this step's scaled rows: set it up on first use, else update it."""
        if self._set_up[key]:
            solver.update(A=self._A, b=self._b)
        else:
            solver.setup(self._P, self._c, self._A, self._b, x_l=self._lo, x_u=x_u)
            self._set_up[key] = True
        return solver

    def _accept(self, residual: float, path: str) -> None:
        self.residual = residual
        self.path = path
        if self.fallback:
            self.fallback = False
            self.status = "solved"

    def _least_squares(self, A: np.ndarray, b: np.ndarray) -> np.ndarray:
        # the objective is divided by max|A|^2 so that it is O(1) whatever the torque scale
        scale = max(float(np.max(np.abs(A))), 1e-12)
        As, bs = A / scale, b / scale
        P = np.asfortranarray(2.0 * (As.T @ As + FALLBACK_EPS * np.diag(self.weights)))
        c = -2.0 * (As.T @ bs)
        if not self._set_up["fallback"]:
            self._fb.settings.max_iter = 200
            self._fb.setup(P, c, x_l=self._lo, x_u=self._hi)
            self._set_up["fallback"] = True
        else:
            self._fb.update(P=P, c=c)
        status = self._fb.solve()
        if status != piqp.PIQP_SOLVED:  # a strictly convex box QP: this should not happen
            raise RuntimeError(f"activation fallback QP failed: {status.name}")
        return np.clip(self._fb.result.x, self._lo, 1.0)
