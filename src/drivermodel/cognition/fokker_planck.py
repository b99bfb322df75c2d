"""Deterministic first-passage distributions on a grid: the Fokker-Planck equation.

For the gap-acceptance trial (TTA(t) = tta0 - t, d(t) = d0 (1 - t/tta0)) with time-varying
drift A(t), noise c(t) and bounds +-b(t). In the relative coordinate y = x / b(t), with
q(y, t) = b p(b y, t), the bounds are fixed at y = +-1 and the Fokker-Planck equation reads
    q_t = -d/dy [(A/b - (b'/b) y) q] + (c^2 / (2 b^2)) q_yy,  q(+-1, t) = 0,
(moving-boundary transformation of dp/dt = -A p_x + (c^2/2) p_xx). It is discretised with
conservative central differences on M cells and BDF2 in time (L-stable; the first step is
backward Euler), so that probability is conserved exactly: what leaves the grid is the
first-passage probability through that bound. The time loop of the plain drift is compiled
with numba (``fokker_planck_steps.march_compiled``: per step and condition the rows of
I - gamma L and one tridiagonal solve by the Thomas algorithm, without pivoting; the tests
hold it to LAPACK's gtsv, which pivots);
without numba all conditions are solved at once in one banded system per time step (LAPACK
gtsv). The attention-gated pair uses one banded system per step (LAPACK gbsv). The systems
and their loop are in :mod:`drivermodel.cognition.fokker_planck_steps`; this module sets up
the grid, the start and the refinement, and sums the outflows into first-passage masses.

Attention-gated drift (two-state chain attending <-> lapsed, rates from the drift component)
is solved exactly as a coupled pair of densities (interleaved, a pentadiagonal system). In a
lapse the drift is 0 and the diffusion scaled by the square of the drift component's noise
factor; at 0 the lapsed density only moves with the bounds (which never widen in these trials,
so its outflow is never negative).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from drivermodel._jit import HAVE_NUMBA
from drivermodel.cognition.fokker_planck_steps import coefficients, drift_and_bound, march
from drivermodel.cognition.model import DecisionModel

_CHUNK = 64  # conditions per banded solve (bounds the memory of the precomputed coefficients)


@dataclass(frozen=True)
class FptSolution:
    """First-passage probabilities per time step, per condition."""

    t: NDArray  # [s] step ends, (n_t + 1,), t[0] = 0
    p_up: NDArray  # [-] P(go bound crossed in (t[n-1], t[n]]), (n_cond, n_t)
    p_low: NDArray  # [-] same for the wait bound

    @property
    def undecided(self) -> NDArray:
        """P(no crossing by t[-1]) per condition."""
        return 1.0 - self.p_up.sum(axis=1) - self.p_low.sum(axis=1)


def _initial(model: DecisionModel, b0: NDArray, y: NDArray, h: float) -> NDArray:
    """Initial density q(y, 0) on the interior nodes, (n_cond, m), integrating to 1."""
    lo, hi = model.start.relative_range(b0)
    lo = np.asarray(lo, dtype=float)[:, None]
    hi = np.asarray(hi, dtype=float)[:, None]
    if np.any(lo <= -1) or np.any(hi >= 1):
        raise ValueError("the start point must lie strictly between the bounds")
    # point mass: split between the two nearest nodes (keeps mass and mean); range: cell overlap
    pos = (lo + 1.0) / h  # node index (node i at -1 + i h)
    i0 = np.floor(pos)
    f = pos - i0
    j = np.arange(1, y.size + 1)[None, :]
    point = ((j == i0) * (1.0 - f) + (j == i0 + 1) * f) / h
    overlap = np.clip(np.minimum(hi, y + h / 2) - np.maximum(lo, y - h / 2), 0.0, None)
    with np.errstate(invalid="ignore", divide="ignore"):
        spread = overlap / ((hi - lo) * h)
    q = np.where(hi > lo, spread, point)
    return q / (q.sum(axis=1, keepdims=True) * h)


def solve_fpt(
    model: DecisionModel,
    tta: ArrayLike,
    distance: ArrayLike,
    t_max: float = 2.5,
    dt: float = 0.01,
    n_cells: int = 50,
    start_substeps: int = 10,
    max_cfl: float = 1.5,
    max_substeps: int = 8,
    right_of_way: ArrayLike = False,
) -> FptSolution:
    """First-passage probabilities per step for each (tta [s], distance [m]) condition.

    ``right_of_way`` (bool, per condition or for all) is the evidence's right-of-way flag, held
    over the window (the drift's ``row_gap`` term).
    ``dt`` [s] is the output (and main integration) step; the first two steps, where the
    density is still a near-point mass and BDF2 would lose its order, are integrated with
    ``start_substeps`` sub-steps each. ``n_cells`` is M, the number of cells across the bounds.
    Central differences with BDF2 are not monotone: where the drift is so strong that the
    density crosses several cells per step, first-passage probabilities can come out negative.
    A chunk where that happens is solved again with steps small enough that, while probability
    is undecided, it crosses at most ``max_cfl`` cells per step (|V| dt / h, V the velocity in
    y), and the result is summed back into the ``dt`` bins; at most ``max_substeps`` per step
    (this bounds time and memory for extreme parameters, e.g. a bound collapsed to ~0 at the
    start, where the remaining round-off-level negatives are then set to 0).
    For the published model the defaults give the final go probability to ~2e-4 and the
    go-time CDF to < 5e-3 at every time (tests and benchmarks/cognition.py measure this).
    """
    tta = np.atleast_1d(np.asarray(tta, dtype=float))
    distance = np.atleast_1d(np.asarray(distance, dtype=float))
    row = np.atleast_1d(np.asarray(right_of_way, dtype=bool))
    tta, distance, row = np.broadcast_arrays(tta, distance, row)
    tta, distance, row = tta.ravel(), distance.ravel(), row.ravel()
    if np.any(tta <= 0) or np.any(distance < 0):
        raise ValueError("need tta > 0 and distance >= 0")
    n_t = int(round(t_max / dt))
    if n_t < 3 or n_cells < 4:
        raise ValueError("need t_max >= 3 dt and n_cells >= 4")
    parts = []
    for s in range(0, tta.size, _CHUNK):
        tt, dd, rr = tta[s : s + _CHUNK], distance[s : s + _CHUNK], row[s : s + _CHUNK]
        up, low = _solve_chunk(model, tt, dd, rr, n_t, dt, n_cells, start_substeps)
        if min(up.min(), low.min()) < -1e-7:  # too coarse where the mass leaves: refine
            undecided = 1.0 - np.cumsum(up + low, axis=1) + up + low  # at each step's start
            sub = _substeps(model, tt, dd, rr, n_t, dt, n_cells, max_cfl, undecided > 1e-6)
            sub = min(sub, max_substeps)
            if sub > 1:
                up, low = _solve_chunk(
                    model, tt, dd, rr, n_t * sub, dt / sub, n_cells, start_substeps
                )
                up = up.reshape(tt.size, n_t, sub).sum(-1)
                low = low.reshape(tt.size, n_t, sub).sum(-1)
        parts.append((up, low))
    p_up = np.concatenate([p[0] for p in parts])
    p_low = np.concatenate([p[1] for p in parts])
    return FptSolution(t=np.arange(n_t + 1) * dt, p_up=p_up, p_low=p_low)


def _substeps(model, tta, dist, row, n_t, dt, M, max_cfl, active) -> int:
    """Steps per output step so that |V| dt / h <= max_cfl (V = A/b - (b'/b) y, |y| <= 1)
    wherever ``active`` (nc, n_t) marks probability still undecided."""
    A, b, bp = drift_and_bound(model, tta, dist, row, np.arange(n_t + 1) * dt)
    with np.errstate(divide="ignore", invalid="ignore"):
        v = (np.abs(A) + np.abs(bp)) / b  # (n_t + 1, nc)
    v = np.maximum(v[:-1], v[1:]).T  # over each step, (nc, n_t)
    v_max = float(np.max(np.where(active, v, 0.0)))
    if not np.isfinite(v_max):
        raise ValueError("the bound must stay > 0 over the window")
    return max(1, int(np.ceil(v_max * dt / (2.0 / M) / max_cfl)))


def _solve_chunk(model, tta, dist, row, n_t, dt, M, k):
    nc = tta.size
    h = 2.0 / M
    y = -1.0 + h * np.arange(1, M)  # interior nodes
    lapse_on, lapse_off = model.drift.lapse_rates()
    ns = 2 if lapse_on > 0 else 1
    b0 = np.asarray(model.bound.height_array(0.0, tta), dtype=float)
    q = np.zeros((nc, M - 1, ns))
    q[:, :, 0] = _initial(model, b0, y, h)
    if ns == 2:  # a decision may start in a lapse
        p_lapsed = model.drift.lapse_at_start()
        q[:, :, 1] = p_lapsed * q[:, :, 0]
        q[:, :, 0] *= 1.0 - p_lapsed
    # phase 1: [0, 2 dt] in 2k fine steps; phase 2: coarse BDF2 from the fine q(dt), q(2 dt)
    hf = dt / k
    t_fine = hf * np.arange(1, 2 * k + 1)
    t_coarse = dt * np.arange(3, n_t + 1)
    compact = ns == 1 and HAVE_NUMBA
    fine = coefficients(model, tta, dist, row, t_fine, np.full(2 * k, hf), M, compact)
    coarse = coefficients(model, tta, dist, row, t_coarse, np.full(n_t - 2, dt), M, compact)
    lap_f = (lapse_on, lapse_off, np.full(2 * k, 2.0 / 3.0 * hf))
    lap_c = (lapse_on, lapse_off, np.full(n_t - 2, 2.0 / 3.0 * dt))
    # the fine phase needs q at t = dt as well: run it in two halves
    qa, qa_prev, top1, bot1 = march([tuple(a[:k] for a in cf) for cf in fine], q, None, lap_f)
    qb, qb_prev, top2, bot2 = march([tuple(a[k:] for a in cf) for cf in fine], qa, qa_prev, lap_f)
    _, _, top3, bot3 = march(coarse, qb, qa, lap_c)

    def weights(cf_list, i):  # outflow weights of each attention state, (n_steps, nc, ns)
        return np.stack([cf[i] for cf in cf_list], axis=-1)

    J_up_f = (weights(fine, 3) * np.concatenate([top1, top2])).sum(-1)  # (2k, nc) [1/s]
    J_lo_f = (weights(fine, 4) * np.concatenate([bot1, bot2])).sum(-1)
    J_up_c = (weights(coarse, 3) * top3).sum(-1)
    J_lo_c = (weights(coarse, 4) * bot3).sum(-1)
    return (
        _absorbed(J_up_f.T, J_up_c.T, hf, dt, k),
        _absorbed(J_lo_f.T, J_lo_c.T, hf, dt, k),
    )


def _bdf2_integral(J: NDArray, h: float, G1: NDArray | None, G0: NDArray) -> NDArray:
    """Cumulative absorbed mass G at each step end from outflows J (nc, n) by the BDF2 rule
    G_n = (4 G_{n-1} - G_{n-2} + 2 h J_n)/3 (backward Euler G_1 = G_0 + h J_1 if G1 is None)."""
    if G1 is None:
        G1 = G0 + h * J[:, :1]
        J = J[:, 1:]
        head = [G1]
    else:
        head = []
    if J.shape[1] == 0:
        return np.hstack(head)
    from scipy.signal import lfilter  # scipy.signal takes ~1.8 s to import: only when solving

    zi = np.hstack([4.0 / 3.0 * G1 - 1.0 / 3.0 * G0, -1.0 / 3.0 * G1])  # filter state
    G = lfilter([2 * h / 3], [1.0, -4.0 / 3.0, 1.0 / 3.0], J, axis=1, zi=zi)[0]
    return np.hstack(head + [G])


def _absorbed(J_fine: NDArray, J_coarse: NDArray, hf: float, dt: float, k: int) -> NDArray:
    """Mass absorbed in each output step (nc, n_t), with the same time rule as the density."""
    zero = np.zeros((J_fine.shape[0], 1))
    G_fine = _bdf2_integral(J_fine, hf, None, zero)  # at hf, 2hf, ..., 2 dt
    G1, G2 = G_fine[:, k - 1 : k], G_fine[:, 2 * k - 1 : 2 * k]
    G_coarse = _bdf2_integral(J_coarse, dt, G2, G1)  # at 3 dt, ..., n_t dt
    return np.diff(np.hstack([zero, G1, G2, G_coarse]), axis=1)
